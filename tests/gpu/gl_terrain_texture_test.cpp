// Retail terrain textures on the real driver (docs/terrain-texture.md "Drawing"): a top view at
// more than one pixel per texel (level 0 only, no minification) of two builtin blocks textured
// from the synthetic terrain images at base_tex_size 32. At every interior vertex the pixel is
// the cell's composite texel at that UV corner MODULATE the CPU vertex colour, for one of the
// cells touching the vertex (the fill rule decides which cell's triangle owns the pixel).
//
// MODULATE as the test computes it: D3DTOP_MODULATE is a·b/255 per channel with the last bit the
// GPU's (docs/terrain-texture.md "Drawing"). The GL program multiplies v_color = c/255 by the
// sampled t/255 in float and the framebuffer's unorm8 conversion rounds to nearest (GL 4.6 §2.3.5,
// llvmpipe's float-to-unorm8 pack), so the expected byte is round(c·t/255) = floor((c·t + 127) /
// 255): 255 is odd, so c·t/255 is never a tie. The vertex colour c is retail's truncated byte
// (light_vertices), the texel t is read from the CPU composite: with CLAMP (blended cells) the
// sample at a UV corner is exactly that corner texel (SW (0, N-1), SE (N-1, N-1), NE (N-1, 0),
// NW (0, 0), rows north to south); with WRAP (uniform cells) bilinear filtering at the corner
// averages the four corner texels of the composite, whose last bit is the filter's, so uniform
// cells allow 1.
#include <cmath>
#include <map>

#include "aclight/builtin_terrain.hpp"
#include "aclight/land_surf_cache.hpp"
#include "aclight/landtex.hpp"
#include "aclight/landtex_merge.hpp"
#include "aclight/load_region.hpp"
#include "aclight/record_id.hpp"
#include "aclight/synthetic_terrain_textures.hpp"
#include "gpu/gl_test_support.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

// The region's TexMerge at base_tex_size 32 (N = 32 at full resolution), and its synthetic
// images in memory.
struct SmallTextures {
  TexMerge merge;
  std::shared_ptr<MemoryTerrainImages> images = std::make_shared<MemoryTerrainImages>();
};

SmallTextures small_textures() {
  SmallTextures t;
  const Region& r = builtin_region();
  t.merge = r.terrain->land_surf.tex_merge;
  t.merge.base_tex_size = 32;
  auto reader_records = std::make_shared<std::map<std::uint32_t, std::vector<std::uint8_t>>>();
  for (DatWriteRecord& rec : synthetic_terrain_texture_records(t.merge, r.terrain->terrain_types)) {
    (*reader_records)[rec.id] = std::move(rec.bytes);
  }
  DatTerrainImages dat(
      RecordReader([reader_records](std::uint32_t id) -> Result<std::vector<std::uint8_t>> {
        auto it = reader_records->find(id);
        if (it == reader_records->end()) return Error{ErrorCode::kNotFound, "missing"};
        return it->second;
      }));
  for (const TMTerrainDesc& d : t.merge.terrain_desc) {
    auto c = dat.colour(d.tex.tex_gid);
    EXPECT_TRUE(c.ok());
    if (c.ok()) (void)t.images->add_colour(**c);
  }
  for (const auto* list : {&t.merge.corner_terrain_maps, &t.merge.side_terrain_maps}) {
    for (const TerrainAlphaMap& m : *list) {
      auto a = dat.alpha(m.texture_id);
      EXPECT_TRUE(a.ok());
      if (a.ok()) (void)t.images->add_alpha(**a);
    }
  }
  for (const auto& m : t.merge.road_maps) {
    auto a = dat.alpha(m.texture_id);
    EXPECT_TRUE(a.ok());
    if (a.ok()) (void)t.images->add_alpha(**a);
  }
  return t;
}

int modulate(int c, int t) {
  return (c * t + 127) / 255;
}

TEST(GlTerrainTextureTests, VertexPixelsAreTheTexelModulateTheVertexColour) {
  ACLIGHT_REQUIRE_GL(ctx);
  const std::array<float, 256> table = terrain_height_table(builtin_region());
  TerrainArea area = builtin_terrain_area();
  area.blocks = 2;
  auto all = builtin_terrain(area, table);
  ASSERT_TRUE(all.ok());
  // The two southern blocks, side by side along x.
  std::vector<Landblock> lbs;
  for (const Landblock& b : *all) {
    if (b.block_y() == area.block_y) lbs.push_back(b);
  }
  ASSERT_EQ(lbs.size(), 2u);
  const TerrainScene scene = make_terrain_scene(lbs, table);
  ASSERT_EQ(scene.cell_pcodes.size(), 2u);

  SmallTextures tex = small_textures();
  MergeOptions mo;
  mo.strict = true;
  LandSurfCacheOptions co;
  co.retain_released = true;  // the test reads the surfaces back after the upload
  LandSurfCache cache(TexMerger(tex.merge, tex.images, mo), co);

  // 0.75 units per pixel: 32 pixels per 24-unit cell, one per texel; pixel centres on the grid.
  constexpr float kUnit = 0.75f;
  constexpr int kW = 2 * 256 + 1, kH = 256 + 1;
  TerrainRenderSettings settings;
  settings.width = kW;
  settings.height = kH;
  settings.camera = Camera::top(-kUnit / 2, 384.0f + kUnit / 2, -kUnit / 2, 192.0f + kUnit / 2,
                                scene.bounds.min.z, scene.bounds.max.z);
  settings.model = LightingModel::preset(LightingModelKind::kRetailTerrain);
  settings.albedo = AlbedoMode::kRetail;
  AtmosphereSnapshot snap;
  snap.amb_bright = 0.35f;
  snap.amb_color_raw = Color8{150, 140, 200, 255};
  snap.sun = Vec3{0.5f, -0.4f, 0.55f};
  snap.dir_color_raw = Color8{255, 220, 170, 255};
  auto renderer = TerrainRenderer::create(*ctx, scene, kW, kH);
  ASSERT_TRUE(renderer.ok()) << renderer.error().message;
  // Drawing textured before the textures are there is an error, not a white picture.
  EXPECT_FALSE((*renderer)->draw(snap, settings).ok());
  auto up = (*renderer)->upload_textures(cache);
  ASSERT_TRUE(up.ok()) << up.error().message;
  EXPECT_EQ(up->cells, 128u);
  ASSERT_TRUE((*renderer)->draw(snap, settings).ok());
  const RgbaImage img = (*renderer)->read_image();

  const FrameLighting frame = make_frame_lighting(snap.lighting(), settings.model);
  // (grid x, grid y) -> each touching cell's expected pixel and whether it is WRAP.
  struct Want {
    std::array<int, 3> rgb;
    bool wrap;
  };
  std::map<std::pair<int, int>, std::vector<Want>> at;
  for (std::size_t bi = 0; bi < scene.blocks.size(); ++bi) {
    const TerrainBlock& b = scene.blocks[bi];
    std::vector<Rgba8> c(b.vertex_normals.size());
    light_vertices(frame, std::span<const Vec3>(b.vertex_normals), std::span<Rgba8>(c));
    const int gx0 = static_cast<int>((b.origin_x() - scene.origin_x) / 24.0f);
    for (int cx = 0; cx < 8; ++cx) {
      for (int cy = 0; cy < 8; ++cy) {
        const std::uint32_t pcode = scene.cell_pcodes[bi][static_cast<std::size_t>(cy + cx * 8)];
        const LandSurface* s = cache.find(pcode);
        ASSERT_NE(s, nullptr);
        ASSERT_FALSE(s->mips.empty());
        const RgbaImage& m = s->mips[0];
        ASSERT_EQ(m.width, 32);
        const int n = m.width;
        auto texel = [&](int x, int y, int ch) {
          return static_cast<int>(m.rgba[(static_cast<std::size_t>(y) * n + x) * 4 + ch]);
        };
        // Corners (dx, dy) from the cell's SW corner and their texel: x = dx (N-1), y =
        // (1-dy)(N-1).
        for (int dx = 0; dx < 2; ++dx) {
          for (int dy = 0; dy < 2; ++dy) {
            const Rgba8 v = c[b.vertex_index(cx + dx, cy + dy)];
            const int vc[3] = {v.r, v.g, v.b};
            Want w{{}, s->single_texture};
            for (int ch = 0; ch < 3; ++ch) {
              const int t = s->single_texture
                                ? (texel(0, 0, ch) + texel(n - 1, 0, ch) + texel(0, n - 1, ch) +
                                   texel(n - 1, n - 1, ch) + 2) /
                                      4
                                : texel(dx * (n - 1), (1 - dy) * (n - 1), ch);
              w.rgb[static_cast<std::size_t>(ch)] = modulate(vc[ch], t);
            }
            at[{gx0 + cx + dx, cy + dy}].push_back(w);
          }
        }
      }
    }
  }
  int checked = 0, exact = 0, clamp_checked = 0, wrap_checked = 0;
  for (const auto& [g, wants] : at) {
    if (g.first == 0 || g.second == 0 || g.first == 16 || g.second == 8) continue;  // outer edge
    const int col = g.first * 32, row = kH - 1 - g.second * 32;
    const std::uint8_t* p = &img.rgba[(static_cast<std::size_t>(row) * kW + col) * 4];
    int best = 256;
    bool best_wrap = false;
    for (const Want& w : wants) {
      const int d = std::max(
          {std::abs(p[0] - w.rgb[0]), std::abs(p[1] - w.rgb[1]), std::abs(p[2] - w.rgb[2])});
      if (d < best) {
        best = d;
        best_wrap = w.wrap;
      }
    }
    EXPECT_LE(best, 1) << "grid " << g.first << "," << g.second << " pixel " << int(p[0]) << ","
                       << int(p[1]) << "," << int(p[2]);
    ++checked;
    exact += best == 0;
    (best_wrap ? wrap_checked : clamp_checked) += 1;
  }
  std::printf("textured top view: %d vertex pixels (%d on CLAMP cells, %d WRAP), %d exact\n",
              checked, clamp_checked, wrap_checked, exact);
  EXPECT_EQ(checked, 15 * 7);
  EXPECT_GT(clamp_checked, 0);
  EXPECT_GT(wrap_checked, 0);
  EXPECT_GE(exact * 10, checked * 9);  // the rounding stated above holds almost everywhere
}

TEST(GlTerrainTextureTests, MissingImagesAreAnErrorNamingTheId) {
  ACLIGHT_REQUIRE_GL(ctx);
  const std::array<float, 256> table = terrain_height_table(builtin_region());
  TerrainArea area = builtin_terrain_area();
  area.blocks = 1;
  auto lbs = builtin_terrain(area, table);
  ASSERT_TRUE(lbs.ok());
  const TerrainScene scene = make_terrain_scene(*lbs, table);
  SmallTextures tex = small_textures();
  // No images at all: the first cell's base texture is missing.
  MergeOptions mo;
  mo.strict = true;
  LandSurfCache cache(TexMerger(tex.merge, std::make_shared<MemoryTerrainImages>(), mo));
  auto renderer = TerrainRenderer::create(*ctx, scene, 64, 64);
  ASSERT_TRUE(renderer.ok());
  auto up = (*renderer)->upload_textures(cache);
  ASSERT_FALSE(up.ok());
  const std::uint32_t pcode = scene.cell_pcodes[0][0];
  const CellTextureChoice choice = choose_cell_texture(tex.merge, pcode);
  const TMTerrainDesc* base = terrain_tex(tex.merge, choice.base);
  ASSERT_NE(base, nullptr);
  const std::string& msg = up.error().message;
  EXPECT_NE(msg.find(format_record_id(base->tex.tex_gid)), std::string::npos) << msg;
  EXPECT_NE(msg.find("cell 0,0"), std::string::npos) << msg;
  // The cache's counts were all given back.
  EXPECT_EQ(cache.stats().in_use, 0u);
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
