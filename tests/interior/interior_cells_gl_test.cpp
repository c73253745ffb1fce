// Cells from the dats drawn by render_interior_cells on the real driver (llvmpipe): pixels next to
// a vertex of the hand-built cell (cell_fixture.hpp) against the hand-worked bake × texture, with
// each ambient reading and the player's light; and the synthetic dungeon through the portal walk
// (docs/interior.md "Drawing cells").
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "aclight/asset_cache.hpp"
#include "aclight/image.hpp"
#include "aclight/interior_cell.hpp"
#include "aclight/interior_gl.hpp"
#include "aclight/load_region.hpp"
#include "aclight/synthetic_assets.hpp"
#include "gpu/gl_test_support.hpp"
#include "interior/cell_fixture.hpp"
#include "support/temp_dir.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

// The floor of cell 0x12340100 covers landblock x 10 … 20, y 30 … 40 at z = 5; vertex 0, baked
// (44, 26, 13) (interior_cell_test.cpp), is its corner (20, 30). An orthographic top view of
// 0.05 m pixels, 201 × 201, puts pixel (200, 200) on that corner and pixel (199, 199), the one
// read, one pixel (0.05, 0.05) inside the floor: there the Gouraud weights are 0.995 for vertex 0
// and 0.005 for the dark vertex 2, which moves no byte by more than 0.25.
constexpr int kPx = 201;
Camera floor_camera() {
  return Camera::top(9.975f, 20.025f, 29.975f, 40.025f, 0.0f, 20.0f);
}

struct Rendered {
  RgbaImage image;
  CellFrameStats stats;
};

class HandCellsGl : public ::testing::Test {
 protected:
  void SetUp() override {
    test::write_hand_built_cells(dir_.path().string());
    auto c = AssetCache::open(dir_.file("portal.dat"), dir_.file("cell.dat"));
    ASSERT_TRUE(c.ok());
    cache_.emplace(std::move(*c));
  }
  std::optional<Rendered> draw(GlContext& ctx, const CellViewOptions& o) {
    auto cell = load_interior_cell(*cache_, test::kHandCell0);
    EXPECT_TRUE(cell.ok());
    Rendered r;
    auto img = render_interior_cells(ctx, *cache_, std::span<const InteriorCell>(&*cell, 1),
                                     floor_camera(), kPx, kPx, o, &r.stats);
    EXPECT_TRUE(img.ok()) << img.error().message;
    if (!img) return std::nullopt;
    r.image = std::move(*img);
    return r;
  }
  test::TempDir dir_;
  std::optional<AssetCache> cache_;
};

const std::uint8_t* pixel(const RgbaImage& img, int x, int y) {
  return &img.rgba[(static_cast<std::size_t>(y) * img.width + x) * 4];
}

// The stated tolerance: 1 byte per channel (the 0.25 of the interpolation above plus the
// rounding of the framebuffer write; the texture is one colour, so its filtering adds nothing).
void expect_rgb(const std::uint8_t* px, double r, double g, double b) {
  EXPECT_NEAR(px[0], r, 1.0);
  EXPECT_NEAR(px[1], g, 1.0);
  EXPECT_NEAR(px[2], b, 1.0);
}

TEST_F(HandCellsGl, BakedColourTimesTexture) {
  ACLIGHT_REQUIRE_GL(ctx);
  CellViewOptions o;
  o.ambient = CellViewOptions::Ambient::kNone;
  o.player_light = false;
  auto r = draw(*ctx, o);
  ASSERT_TRUE(r);
  // (44, 26, 13) × texel (255, 128, 255)/255 = (44, 13.05, 13).
  expect_rgb(pixel(r->image, 199, 199), 44, 26 * 128 / 255.0, 13);
  // Outside the floor: the clear colour, black.
  expect_rgb(pixel(r->image, 5, 100), 0, 0, 0);
  EXPECT_EQ(r->stats.cells, 1u);
  EXPECT_EQ(r->stats.cell_subsets, 1u);        // the textured floor
  EXPECT_EQ(r->stats.skipped_untextured, 1u);  // the solid-colour wall (skipNoTexture)
  EXPECT_EQ(r->stats.objects, 0u);             // the Setup has a light and no parts
}

TEST_F(HandCellsGl, EnclosedCellAmbientBothReadings) {
  ACLIGHT_REQUIRE_GL(ctx);
  CellViewOptions o;
  o.player_light = false;
  o.ambient = CellViewOptions::Ambient::kAllChannels;
  auto all = draw(*ctx, o);
  ASSERT_TRUE(all);
  // SetWorldAmbientLight(0.2, white) on every channel: D3D ambient (51, 51, 51), Ma = 1:
  // (44 + 51, 26 + 51, 13 + 51) = (95, 77, 64), × texel: (95, 38.65, 64).
  expect_rgb(pixel(all->image, 199, 199), 95, 77 * 128 / 255.0, 64);
  o.ambient = CellViewOptions::Ambient::kRedOnly;
  auto red = draw(*ctx, o);
  ASSERT_TRUE(red);
  // As decompiled, red only: ambient (51, 255, 255): green and blue saturate, (95, 255, 255)
  // × texel = (95, 128, 255), the cyan cast of docs/interior.md.
  expect_rgb(pixel(red->image, 199, 199), 95, 128, 255);
}

TEST_F(HandCellsGl, PlayerLightThroughMinimizeEnvcellLighting) {
  ACLIGHT_REQUIRE_GL(ctx);
  CellViewOptions o;
  o.ambient = CellViewOptions::Ambient::kNone;
  o.player_light = true;
  o.player = Vec3{15, 35, 13};  // its light 2 higher: 10 above the floor's centre
  auto r = draw(*ctx, o);
  ASSERT_TRUE(r);
  // At every floor corner the light is at (±5, ±5, 10): d² = 150, N̂·L̂ = 10/√150, atten 1/√150,
  // Ld = 1 × 2.25: 2.25·10/150 = 0.15 (38.25 bytes) added per vertex, interpolated.
  // (44 + 38.25, 26 + 38.25, 13 + 38.25) × texel = (82.25, 32.24, 51.25).
  expect_rgb(pixel(r->image, 199, 199), 82.25, 64.25 * 128 / 255.0, 51.25);
}

TEST(SyntheticDungeonGl, CorridorThroughThePortals) {
  ACLIGHT_REQUIRE_GL(ctx);
  test::TempDir dir;
  ASSERT_TRUE(write_synthetic_assets(dir.file("syn"), builtin_region()).ok());
  auto cache =
      AssetCache::open(dir.file("syn/client_portal.dat"), dir.file("syn/client_cell_1.dat"));
  ASSERT_TRUE(cache.ok());
  auto walk = portal_walk(*cache, kSynthDungeonCells[0]);
  ASSERT_TRUE(walk.ok());
  std::vector<InteriorCell> cells;
  for (std::uint32_t id : *walk) cells.push_back(*load_interior_cell(*cache, id));
  ASSERT_EQ(cells.size(), 3u);
  CellViewOptions o;
  o.ambient = CellViewOptions::Ambient::kAllChannels;
  o.player = Vec3{63, 85, 2};
  CellFrameStats stats;
  // From the first room along the corridor (the dungeon sits at landblock (60, 80, 0)).
  const Camera cam = Camera::look_at(Vec3{63, 85, 2}, Vec3{90, 85, 1.5f}, 67.5f, 1.5f, 0.05f, 500);
  auto img = render_interior_cells(*ctx, *cache, cells, cam, 480, 320, o, &stats);
  ASSERT_TRUE(img.ok()) << img.error().message;
  EXPECT_EQ(stats.cells, 3u);
  EXPECT_EQ(stats.cell_subsets, 9u);        // stone, floor, ceiling in each cell
  EXPECT_EQ(stats.skipped_untextured, 3u);  // the black portal polygons
  EXPECT_EQ(stats.objects, 4u);             // a torch in each, the crate in the corridor
  EXPECT_EQ(stats.static_lights, 3u);
  // Something is lit: the picture is not the black clear colour.
  std::size_t lit = 0;
  for (std::size_t i = 0; i < img->rgba.size(); i += 4) lit += img->rgba[i] > 40 ? 1 : 0;
  EXPECT_GT(lit, 1000u);
  (void)write_png_rgba(std::string(ACLIGHT_TEST_TMP) + "/interior_cells.png", *img);
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
