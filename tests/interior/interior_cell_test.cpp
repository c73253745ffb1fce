// Interior cells from the dats (aclight/interior_cell.hpp) and `aclight bake` on them: the
// hand-built cells of cell_fixture.hpp, whose bake is worked out by hand, and the synthetic
// dungeon's portal walk (docs/interior.md "Cells from the dats").
#include "aclight/interior_cell.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "aclight/asset_cache.hpp"
#include "aclight/image.hpp"
#include "aclight/load_region.hpp"
#include "aclight/synthetic_assets.hpp"
#include "interior/cell_fixture.hpp"
#include "support/cli_runner.hpp"
#include "support/temp_dir.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

// The worked example of docs/interior.md "The static-light bake": a vertex facing a point light
// 2 away, falloff 5, intensity 1: dist² = 4, dist = 2 < range 6.5; s = (2 + 0.5·2)/1.5 = 2;
// a = s/(dist²·dist) = 0.25; w = 0.25·(1 − 2/6.5) = 0.1730769. Colour 0xFFFF994C is
// (1, 153/255 = 0.6, 76/255 = 0.2980392): r = trunc(0.1730769·255 = 44.13) = 44,
// g = trunc(0.1038462·255 = 26.48) = 26, b = trunc(0.0515837·255 = 13.15) = 13.
constexpr Rgba8 kFacing{44, 26, 13, 255};
constexpr Rgba8 kDark{0, 0, 0, 255};

class HandCells : public ::testing::Test {
 protected:
  void SetUp() override {
    test::write_hand_built_cells(dir_.path().string());
    auto c = AssetCache::open(dir_.file("portal.dat"), dir_.file("cell.dat"));
    ASSERT_TRUE(c.ok()) << c.error().message;
    cache_.emplace(std::move(*c));
  }
  test::TempDir dir_;
  std::optional<AssetCache> cache_;
};

TEST_F(HandCells, LightsConvertIntoTheTurnedCellFrame) {
  auto lights = gather_cell_lights(*cache_, *cache_->env_cell(test::kHandCell0).value());
  ASSERT_TRUE(lights.ok()) << lights.error().message;
  ASSERT_EQ(lights->size(), 2u);
  // Nearest the cell origin first: its own light at (0, 0, 2) (dist² 4), then the visible
  // cell's at (10, 0, 2) (dist² 104).
  const CellLight& own = (*lights)[0];
  EXPECT_EQ(own.cell_id, test::kHandCell0);
  EXPECT_EQ(own.object_id, test::kHandSetup);
  EXPECT_NEAR(own.light.position.x, 0.0f, 1e-5f);
  EXPECT_NEAR(own.light.position.y, 0.0f, 1e-5f);
  EXPECT_NEAR(own.light.position.z, 2.0f, 1e-5f);
  EXPECT_EQ(own.light.type, LightType::kPoint);
  EXPECT_EQ(own.light.color, (Vec3{1.0f, 153.0f / 255.0f, 76.0f / 255.0f}));
  EXPECT_EQ(own.light.falloff, 5.0f);
  const CellLight& seen = (*lights)[1];
  EXPECT_EQ(seen.cell_id, test::kHandCell1);
  EXPECT_NEAR(seen.light.position.x, 10.0f, 1e-5f);
  EXPECT_NEAR(seen.light.position.y, 0.0f, 1e-5f);
  EXPECT_NEAR(seen.light.position.z, 2.0f, 1e-5f);
  EXPECT_NEAR(seen.distance_sq, 104.0f, 1e-3f);
}

TEST_F(HandCells, BakeByHand) {
  auto cell = load_interior_cell(*cache_, test::kHandCell0);
  ASSERT_TRUE(cell.ok()) << cell.error().message;
  ASSERT_EQ(cell->baked.size(), 8u);
  EXPECT_EQ(cell->baked[0], kFacing);  // 2 below its own light
  EXPECT_EQ(cell->baked[1], kFacing);  // 2 below the visible cell's light
  // Vertex 2 (10, 10, 0) is √104 = 10.2 from both lights, past the range 6.5.
  EXPECT_EQ(cell->baked[2], kDark);
  EXPECT_EQ(cell->baked[3], kDark);  // (0, 10): √104 from its own light, √204 from the other
  // The wall (normal −x) at (10, 0, 0), 2 from the second light: N·D = 0 (the light is in the
  // wall's plane), s = (0 + 1)/1.5 = 2/3, a = (2/3)/8 = 1/12, w = (1/12)·(1 − 2/6.5) =
  // 0.0576923: (trunc 14.71, trunc 8.83, trunc 4.38) = (14, 8, 4).
  EXPECT_EQ(cell->baked[4], (Rgba8{14, 8, 4, 255}));
  // (10, 0, 4) is 2 above the light, again in the wall's plane: the same (14, 8, 4).
  EXPECT_EQ(cell->baked[5], (Rgba8{14, 8, 4, 255}));
  EXPECT_EQ(cell->baked[6], kDark);
  // The triangle corners of the floor subset carry the same bytes as their vertices.
  ASSERT_EQ(cell->mesh.subsets.size(), 2u);
  ASSERT_EQ(cell->subset_baked[0].size(), 6u);  // two fan triangles (0, 1, 2), (0, 2, 3)
  EXPECT_EQ(cell->subset_baked[0][0], kFacing);
  EXPECT_EQ(cell->subset_baked[0][1], kFacing);
  EXPECT_EQ(cell->subset_baked[0][2], kDark);
  EXPECT_EQ(cell->subset_surfaces[0], test::kHandTexturedSurface);
  EXPECT_EQ(cell->subset_surfaces[1], test::kHandSolidSurface);
}

TEST_F(HandCells, OwnLightsOnly) {
  InteriorCellOptions o;
  o.lights_from_visible_cells = false;
  auto cell = load_interior_cell(*cache_, test::kHandCell0, o);
  ASSERT_TRUE(cell.ok());
  EXPECT_EQ(cell->lights.size(), 1u);
  EXPECT_EQ(cell->baked[0], kFacing);
  EXPECT_EQ(cell->baked[1], kDark);  // 10.2 from the own light
}

TEST_F(HandCells, MaxLightsKeepsTheNearest) {
  InteriorCellOptions o;
  o.max_lights = 1;
  auto cell = load_interior_cell(*cache_, test::kHandCell0, o);
  ASSERT_TRUE(cell.ok());
  ASSERT_EQ(cell->lights.size(), 1u);
  EXPECT_EQ(cell->lights[0].cell_id, test::kHandCell0);
}

TEST_F(HandCells, ErrorsNameTheRecord) {
  auto missing = load_interior_cell(*cache_, 0x12340105u);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("0x12340105"), std::string::npos)
      << missing.error().message;
  auto not_cell = load_interior_cell(*cache_, 0x1234FFFFu);
  ASSERT_FALSE(not_cell.ok());
  EXPECT_NE(not_cell.error().message.find("0x1234FFFF"), std::string::npos);
}

TEST_F(HandCells, PortalWalk) {
  auto walk = portal_walk(*cache_, test::kHandCell1);
  ASSERT_TRUE(walk.ok()) << walk.error().message;
  EXPECT_EQ(*walk, (std::vector<std::uint32_t>{test::kHandCell1, test::kHandCell0}));
  PortalWalkOptions one;
  one.max_depth = 0;
  EXPECT_EQ(*portal_walk(*cache_, test::kHandCell1, one),
            (std::vector<std::uint32_t>{test::kHandCell1}));
}

TEST(SyntheticDungeon, PortalWalkReachesTheThreeCells) {
  test::TempDir dir;
  ASSERT_TRUE(write_synthetic_assets(dir.file("syn"), builtin_region()).ok());
  auto cache =
      AssetCache::open(dir.file("syn/client_portal.dat"), dir.file("syn/client_cell_1.dat"));
  ASSERT_TRUE(cache.ok());
  EXPECT_EQ(*portal_walk(*cache, kSynthDungeonCells[0]),
            (std::vector<std::uint32_t>{kSynthDungeonCells[0], kSynthDungeonCells[1],
                                        kSynthDungeonCells[2]}));
  EXPECT_EQ(*portal_walk(*cache, kSynthDungeonCells[2]),
            (std::vector<std::uint32_t>{kSynthDungeonCells[2], kSynthDungeonCells[1],
                                        kSynthDungeonCells[0]}));
  // Each cell is baked with the three torches (its own and its two visible cells').
  for (std::uint32_t id : kSynthDungeonCells) {
    auto cell = load_interior_cell(*cache, id);
    ASSERT_TRUE(cell.ok()) << cell.error().message;
    EXPECT_EQ(cell->lights.size(), 3u);
    EXPECT_EQ(cell->lights[0].cell_id, id);  // its own torch is the nearest to its origin
  }
}

// ---- the CLI ----

using test::CliRun;

CliRun run(const test::TempDir&, const std::string& args) {
  return test::run_cli(args);
}

class BakeCli : public HandCells {
 protected:
  void SetUp() override {
    if (!test::cli_built()) GTEST_SKIP() << "aclight CLI not built";
    HandCells::SetUp();
  }
  std::string args(const std::string& more) const {
    return "bake " + dir_.file("cell.dat") + " 0x12340100 --portal " + dir_.file("portal.dat") +
           " " + more;
  }
};

TEST_F(BakeCli, JsonHoldsTheHandWorkedBytes) {
  const CliRun r = run(dir_, args("--json"));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["cell"], "0x12340100");
  EXPECT_EQ(j["vertex_count"], 8);
  ASSERT_EQ(j["lights"].size(), 2u);
  EXPECT_EQ(j["lights"][0]["cell"], "0x12340100");
  EXPECT_EQ(j["lights"][0]["object"], "0x02000001");
  EXPECT_EQ(j["lights"][0]["type"], "point");
  EXPECT_EQ(j["lights"][1]["cell"], "0x12340101");
  ASSERT_EQ(j["vertices"].size(), 8u);
  EXPECT_EQ(j["vertices"][0]["rgba"], nlohmann::json::parse("[44, 26, 13, 255]"));
  EXPECT_EQ(j["vertices"][1]["rgba"], nlohmann::json::parse("[44, 26, 13, 255]"));
  EXPECT_EQ(j["vertices"][2]["rgba"], nlohmann::json::parse("[0, 0, 0, 255]"));
  EXPECT_EQ(j["vertices"][4]["rgba"], nlohmann::json::parse("[14, 8, 4, 255]"));
  EXPECT_EQ(j["vertices"][0]["position"], nlohmann::json::parse("[0, 0, 0]"));
}

TEST_F(BakeCli, OwnLightsAndText) {
  CliRun r = run(dir_, args("--json --own-lights"));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["lights"].size(), 1u);
  EXPECT_EQ(j["vertices"][1]["rgba"], nlohmann::json::parse("[0, 0, 0, 255]"));
  r = run(dir_, args(""));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("rgba 44 26 13 255"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("2 static lights"), std::string::npos) << r.out;
}

TEST_F(BakeCli, ErrorsExitOne) {
  CliRun r = run(
      dir_, "bake " + dir_.file("cell.dat") + " 0x12340109 --portal " + dir_.file("portal.dat"));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("0x12340109"), std::string::npos) << r.err;
  r = run(dir_, "bake " + dir_.file("cell.dat") + " cell --portal " + dir_.file("portal.dat"));
  EXPECT_EQ(r.code, 2);  // an unparsable CELL id is bad usage (docs/cli.md "Exit codes")
  r = run(dir_, "bake " + dir_.file("cell.dat") + " 0x12340100");  // no --portal
  EXPECT_EQ(r.code, 2);
}

// `render --cell` and `bake --png` need the GL renderer and an EGL device; without them the CLI
// exits 1 naming the cause, and these tests skip.
bool no_gl(const CliRun& r) {
  return r.code == 1 && (r.err.find("EGL") != std::string::npos ||
                         r.err.find("no GL renderer") != std::string::npos);
}

// The CLI draws through llvmpipe here: in the sanitizer build its JIT allocations have no
// symbolised frame a suppression could name, so the child runs without leak detection, as the GL
// tests do (docs/gpu.md "Sanitizer build and llvmpipe"); every other check stays on.
void gl_children_without_leak_check() {
  setenv("ASAN_OPTIONS", "detect_leaks=0:abort_on_error=1", 1);
}

TEST_F(BakeCli, PngOfTheCell) {
  gl_children_without_leak_check();
  const CliRun r = run(dir_, args("--png " + dir_.file("bake.png") + " --size 160x120"));
  if (no_gl(r)) GTEST_SKIP() << r.err;
  ASSERT_EQ(r.code, 0) << r.err;
  auto img = read_png_rgba(dir_.file("bake.png"));
  ASSERT_TRUE(img.ok());
  EXPECT_EQ(img->width, 160);
  EXPECT_EQ(img->height, 120);
}

TEST(RenderCellCli, SyntheticDungeonThroughThePortals) {
  if (!test::cli_built()) GTEST_SKIP() << "aclight CLI not built";
  gl_children_without_leak_check();
  test::TempDir dir;
  ASSERT_EQ(run(dir, "synth assets -o " + dir.file("syn")).code, 0);
  const std::string dats = " --portal " + dir.file("syn/client_portal.dat") + " --cell-dat " +
                           dir.file("syn/client_cell_1.dat");
  CliRun r =
      run(dir, "render --cell 0x01010100" + dats + " --size 320x200 -o " + dir.file("a.png"));
  if (no_gl(r)) GTEST_SKIP() << r.err;
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("cells 0x01010100 0x01010101 0x01010102"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(3 untextured skipped), 4 objects, 3 static lights"), std::string::npos)
      << r.err;
  EXPECT_EQ(r.out, "");  // the result is the file; the note is on stderr (docs/cli.md)
  auto img = read_png_rgba(dir.file("a.png"));
  ASSERT_TRUE(img.ok());
  EXPECT_EQ(img->width, 320);
  // The red-only default saturates green and blue before the texture (docs/interior.md
  // "Ambient"): a cyan cast, where the all-channel reading leaves the warm torchlight on grey.
  r = run(dir, "render --cell 0x01010100" + dats + " --ambient all --size 320x200 -o " +
                   dir.file("a2.png"));
  ASSERT_EQ(r.code, 0) << r.err;
  auto all = read_png_rgba(dir.file("a2.png"));
  ASSERT_TRUE(all.ok());
  const auto mean = [](const RgbaImage& m, int c) {
    double sum = 0;
    for (std::size_t i = 0; i < m.rgba.size(); i += 4) sum += m.rgba[i + c];
    return sum / static_cast<double>(m.rgba.size() / 4);
  };
  EXPECT_GT(mean(*img, 1), mean(*img, 0) + 20);  // red-only: green well above red
  EXPECT_GT(mean(*img, 2), mean(*img, 0) + 20);
  EXPECT_GE(mean(*all, 0), mean(*all, 2));         // all channels: red at least blue (warm)
  EXPECT_NEAR(mean(*img, 0), mean(*all, 0), 1.0);  // red is the same in both readings
  // The walk can be limited, the camera placed, the ambient switched.
  r = run(dir, "render --cell 0x01010101" + dats +
                   " --walk none --ambient all --player-light off --eye 262,277,1.8 --target "
                   "272,277,1.5 --size 160x100 -o " +
                   dir.file("b.png"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("cells 0x01010101;"), std::string::npos) << r.err;
  // Errors: usage 2 (no --portal/--cell-dat, an unknown --ambient), data 1 (no such cell).
  EXPECT_EQ(run(dir, "render --cell 0x01010100 -o " + dir.file("c.png")).code, 2);
  EXPECT_EQ(run(dir, "render --cell 0x01010109" + dats + " -o " + dir.file("c.png")).code, 1);
  EXPECT_EQ(
      run(dir, "render --cell 0x01010100" + dats + " --ambient cyan -o " + dir.file("c.png")).code,
      2);
  EXPECT_EQ(run(dir, "render -o " + dir.file("c.png")).code, 2);  // neither REGION nor --cell
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
