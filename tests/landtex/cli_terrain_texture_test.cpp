// `aclight terrain-texture`, run as a user would against a portal dat (region + textures) and a
// cell dat built here from the encoders. Expected choices: the west-road example
// (docs/terrain-texture.md "Worked examples").
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "aclight/dat.hpp"
#include "aclight/image.hpp"
#include "aclight/landblock.hpp"
#include "aclight/load_region.hpp"
#include "aclight/texture.hpp"
#include "support/cli_runner.hpp"
#include "support/temp_dir.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

std::uint16_t word(std::uint32_t type, std::uint32_t road = 0) {
  return static_cast<std::uint16_t>((type << 2) | road);
}

class CliTerrainTexture : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!test::cli_built()) GTEST_SKIP() << "aclight CLI not built";
    Region region = builtin_region();
    TexMerge& m = region.terrain->land_surf.tex_merge;
    m.base_tex_size = 16;  // 8 x 8 sources tiled 2 x 2, 8 x 8 alpha maps (replicate, up = 2)
    DatWriter w;
    w.add(kRegionRecordId, encode_region(region));
    const auto image = [&](std::uint32_t tex, std::uint32_t rs, PixelFormat f,
                           std::vector<std::uint8_t> data) {
      w.add(tex, encode_surface_texture(SurfaceTexture{tex, 0, 2, {rs}}));
      w.add(rs, encode_render_surface(RenderSurface{rs, 0, 8, 8, f, std::move(data), 0}));
    };
    for (const TMTerrainDesc& d : m.terrain_desc) {
      const auto t = static_cast<std::uint8_t>(d.terrain_type);
      std::vector<std::uint8_t> px;
      for (int i = 0; i < 64; ++i)
        px.insert(px.end(), {t, static_cast<std::uint8_t>(4 * t), 9, 255});
      image(d.tex.tex_gid, 0x06F00000u + d.terrain_type, PixelFormat::kA8R8G8B8, px);
    }
    std::uint32_t rs = 0x06F00100u;
    for (const auto& a : m.corner_terrain_maps) {
      image(a.texture_id, rs++, PixelFormat::kCustomLscapeAlpha, std::vector<std::uint8_t>(64, 0));
    }
    for (const auto& a : m.side_terrain_maps) {
      image(a.texture_id, rs++, PixelFormat::kCustomLscapeAlpha, std::vector<std::uint8_t>(64, 0));
    }
    for (const auto& a : m.road_maps) {
      image(a.texture_id, rs++, PixelFormat::kCustomLscapeAlpha,
            std::vector<std::uint8_t>(64, 128));
    }
    portal_ = dir_.file("portal.dat");
    ASSERT_TRUE(w.write(portal_).ok());
    // Landblock 0xA9B4: grass, and cell (3, 5) has the corners of the west-road example
    // (docs/terrain-texture.md "Worked examples").
    Landblock b;
    b.id = landblock_id(0xA9, 0xB4);
    b.terrain.fill(word(1));
    b.terrain[Landblock::index(3, 5)] = word(1, 1);
    b.terrain[Landblock::index(4, 6)] = word(8);
    b.terrain[Landblock::index(3, 6)] = word(8, 1);
    DatWriter c;
    c.add(b.id, encode_landblock(b));
    cell_ = dir_.file("cell.dat");
    ASSERT_TRUE(c.write(cell_).ok());
  }
  test::TempDir dir_;
  std::string portal_, cell_;
};

TEST_F(CliTerrainTexture, JsonChoicesOfACell) {
  test::CliRun r = test::run_cli("terrain-texture " + portal_ + " --landblock " + cell_ +
                                 " 0xA9B4 --cell 3,5 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j, nlohmann::json::parse(R"({"pcode": "0x14108508", "base": 1,
      "overlays": [{"terrain": 8, "code": 12, "map": 0, "rotation": 3}],
      "roads": [{"code": 9, "map": 0, "rotation": 0}],
      "full_road": false, "single_texture": false})"));
}

TEST_F(CliTerrainTexture, WritesTheMergedTexture) {
  const std::string png = dir_.file("cell.png");
  test::CliRun r = test::run_cli("terrain-texture " + portal_ + " --pcode 0x14108508 -o " + png);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("0x14108508"), std::string::npos) << r.out;
  auto img = read_png_rgba(png);
  ASSERT_TRUE(img.ok()) << img.error().message;
  ASSERT_EQ(img->width, 16);
  // Side map 0 everywhere: all dirt (B 8, G 32, R 9); then road (B 32, G 128, R 9) at a = 128:
  // floor((dirt + road) / 2) per byte. PNG is R, G, B, 255.
  const std::uint8_t* p = img->rgba.data() + (7 * 16 + 5) * 4;
  EXPECT_EQ(p[0], (9 + 9) / 2);
  EXPECT_EQ(p[1], (32 + 128) / 2);
  EXPECT_EQ(p[2], (8 + 32) / 2);
  EXPECT_EQ(p[3], 255);
}

TEST_F(CliTerrainTexture, ContactSheetOfALandblock) {
  const std::string sheet = dir_.file("sheet.png");
  test::CliRun r = test::run_cli("terrain-texture " + portal_ + " --landblock " + cell_ +
                                 " 0xA9B4 --contact-sheet " + sheet + " --json --tile 16");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  // Distinct codes of the block: all-grass, and the cells touching vertices (3,5), (4,6), (3,6).
  int cells = 0;
  for (const auto& c : j["codes"]) cells += c["cells"].get<int>();
  EXPECT_EQ(cells, 64);
  EXPECT_GE(j["codes"].size(), 5u);
  EXPECT_TRUE(read_png_rgba(sheet).ok());
}

TEST_F(CliTerrainTexture, BuiltinLandscapeWithSyntheticTextures) {
  // No retail file: the builtin region, a block of the builtin landscape, synthetic textures.
  const std::string sheet = dir_.file("builtin.png");
  test::CliRun r =
      test::run_cli("terrain-texture builtin --landblock builtin 0xA9B4 --contact-sheet " + sheet +
                    " --json --tile 32");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const auto& c : j["codes"]) EXPECT_TRUE(c["built"].get<bool>()) << c;
  EXPECT_TRUE(read_png_rgba(sheet).ok());
  const std::string png = dir_.file("one.png");
  r = test::run_cli("terrain-texture builtin --pcode 0x1000A1F4 -o " + png);
  ASSERT_EQ(r.code, 0) << r.err;
  auto img = read_png_rgba(png);
  ASSERT_TRUE(img.ok());
  EXPECT_EQ(img->width, 256);
}

TEST_F(CliTerrainTexture, ErrorsAreClear) {
  test::CliRun r = test::run_cli("terrain-texture " + portal_);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--pcode"), std::string::npos) << r.err;
  r = test::run_cli("terrain-texture " + portal_ + " --landblock " + cell_ + " 0xA9B4 --cell 8,0");
  EXPECT_EQ(r.code, 2);
  r = test::run_cli("terrain-texture " + portal_ + " --landblock " + cell_ + " 0x0101 --cell 0,0");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("0x0101FFFF"), std::string::npos) << r.err;
  // A texture missing from the portal names its id.
  r = test::run_cli("terrain-texture builtin --portal " + cell_ + " --pcode 0x10008508 -o " +
                    dir_.file("x.png"));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("0x05F00001"), std::string::npos) << r.err;
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
