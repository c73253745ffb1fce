// `aclight show` and `aclight extract --png/--contact-sheet` for the texture family, run as a
// user would against a dat built here from the encoders (docs/assets.md).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "aclight/dat.hpp"
#include "aclight/image.hpp"
#include "aclight/palette.hpp"
#include "aclight/surface.hpp"
#include "aclight/texture.hpp"
#include "assets/hex_bytes.hpp"
#include "support/cli_runner.hpp"
#include "support/temp_dir.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

class CliTexture : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!test::cli_built()) GTEST_SKIP() << "aclight CLI not built";
    DatWriter w;
    // The worked examples of docs/assets.md, through the encoders.
    w.add(0x04000001u, encode_palette(Palette{0x04000001u, {0xFF000000u, 0xFFFF8000u}}));
    w.add(0x05000001u, encode_surface_texture(SurfaceTexture{0x05000001u, 0, 2, {0x06000002u}}));
    w.add(0x06000001u,
          encode_render_surface(RenderSurface{0x06000001u, 0, 4, 4, PixelFormat::kDxt1,
                                              test::hex_bytes("1F 00 00 F8 E4 E4 E4 E4"), 0}));
    w.add(0x06000002u,
          encode_render_surface(RenderSurface{0x06000002u, 0, 2, 1, PixelFormat::kIndex16,
                                              test::hex_bytes("00 00 01 00"), 0x04000001u}),
          true);
    Surface textured;
    textured.type = kSurfaceBase1Image;
    textured.texture_id = 0x05000001u;
    textured.diffuse = 1.0f;
    w.add(0x08000001u, encode_surface(textured));
    Surface solid;
    solid.type = kSurfaceBase1Solid;
    solid.color = 0xFF6F3916u;
    solid.translucency = 0.25f;
    solid.luminosity = 0.1f;
    solid.diffuse = 1.0f;
    w.add(0x08000002u, encode_surface(solid));
    Surface clip = textured;
    clip.type = kSurfaceBase1ClipMap;
    w.add(0x08000003u, encode_surface(clip));
    Surface broken = textured;
    broken.texture_id = 0x05000099u;  // absent
    w.add(0x08000004u, encode_surface(broken));
    dat_ = dir_.file("portal.dat");
    ASSERT_TRUE(w.write(dat_).ok());
  }

  // ordered_json keeps the printed key order ("type" and "id" come first).
  nlohmann::ordered_json show(const std::string& id) {
    test::CliRun r = test::run_cli("show " + dat_ + " " + id + " --json");
    EXPECT_EQ(r.code, 0) << r.err;
    return nlohmann::ordered_json::parse(r.out);
  }

  RgbaImage png(const std::string& args) {
    const std::string file = dir_.file("out.png");
    test::CliRun r = test::run_cli("extract " + dat_ + " " + args + " --png " + file);
    EXPECT_EQ(r.code, 0) << r.err;
    auto img = read_png_rgba(file);
    EXPECT_TRUE(img.ok());
    return img.ok() ? *img : RgbaImage{};
  }

  test::TempDir dir_;
  std::string dat_;
};

TEST_F(CliTexture, ShowPalette) {
  const auto j = show("0x04000001");
  EXPECT_EQ(j.begin().key(), "type");
  EXPECT_EQ(std::next(j.begin()).key(), "id");
  EXPECT_EQ(j["type"], "palette");
  EXPECT_EQ(j["id"], "0x04000001");
  EXPECT_EQ(j["colors"], nlohmann::ordered_json::parse(R"(["0xFF000000", "0xFFFF8000"])"));
}

TEST_F(CliTexture, ShowSurfaceTexture) {
  const auto j = show("0x05000001");
  EXPECT_EQ(j["type"], "surface_texture");
  EXPECT_EQ(j["levels"], nlohmann::ordered_json::parse(R"(["0x06000002"])"));
}

TEST_F(CliTexture, ShowRenderSurface) {
  const auto d = show("0x06000001");
  EXPECT_EQ(d["type"], "render_surface");
  EXPECT_EQ(d["id"], "0x06000001");
  EXPECT_EQ(d["width"], 4);
  EXPECT_EQ(d["height"], 4);
  EXPECT_EQ(d["format"], "DXT1");
  EXPECT_EQ(d["format_code"], 0x31545844u);
  EXPECT_EQ(d["data_length"], 8);
  EXPECT_TRUE(d["default_palette"].is_null());
  const auto i = show("0x06000002");  // stored compressed in the dat
  EXPECT_EQ(i["format"], "INDEX16");
  EXPECT_EQ(i["format_code"], 101);
  EXPECT_EQ(i["data_length"], 4);
  EXPECT_EQ(i["default_palette"], "0x04000001");
}

TEST_F(CliTexture, ShowSurface) {
  const auto t = show("0x08000001");
  EXPECT_EQ(t["type"], "surface");
  EXPECT_EQ(t["id"], "0x08000001");
  EXPECT_EQ(t["flags"], 2);
  EXPECT_EQ(t["texture"], "0x05000001");
  EXPECT_TRUE(t["palette"].is_null());  // stored 0
  EXPECT_TRUE(t["color"].is_null());
  EXPECT_EQ(t["translucency"], 0.0);
  EXPECT_EQ(t["diffuse"], 1.0);
  const auto s = show("0x08000002");
  EXPECT_EQ(s["flags"], 1);
  EXPECT_TRUE(s["texture"].is_null());
  EXPECT_TRUE(s["palette"].is_null());
  EXPECT_EQ(s["color"], "0xFF6F3916");
  EXPECT_EQ(s["translucency"], 0.25);
  // 0.1f prints in shortest round-trip form, not as 0.10000000149011612.
  EXPECT_EQ(s["luminosity"].dump(), "0.1");
}

TEST_F(CliTexture, ShowTextPrintsASummary) {
  test::CliRun r = test::run_cli("show " + dat_ + " 0x06000001");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("DXT1"), std::string::npos) << r.out;
}

TEST_F(CliTexture, ExtractRenderSurfacePng) {
  // The DXT1 worked example: rows of blue, red, (128, 0, 128), transparent black.
  const RgbaImage img = png("0x06000001");
  ASSERT_EQ(img.width, 4);
  ASSERT_EQ(img.height, 4);
  const std::vector<std::uint8_t> row{0, 0, 255, 255, 255, 0, 0, 255, 128, 0, 128, 255, 0, 0, 0, 0};
  for (int y = 0; y < 4; ++y) {
    EXPECT_EQ(std::vector<std::uint8_t>(img.rgba.begin() + 16 * y, img.rgba.begin() + 16 * y + 16),
              row);
  }
}

TEST_F(CliTexture, ExtractSurfaceTextureAndSurfacePng) {
  // The SurfaceTexture's level is the INDEX16 texture: opaque black, orange.
  const std::vector<std::uint8_t> opaque{0, 0, 0, 255, 255, 128, 0, 255};
  EXPECT_EQ(png("0x05000001").rgba, opaque);
  EXPECT_EQ(png("0x08000001").rgba, opaque);  // Base1Image surface
  // The clipmap surface: indices 0 and 1 are below 8, both transparent.
  EXPECT_EQ(png("0x08000003").rgba, std::vector<std::uint8_t>(8, 0));
  EXPECT_EQ(png("0x06000002 --clipmap").rgba, std::vector<std::uint8_t>(8, 0));
  // A solid surface: a 16 × 16 swatch of (111, 57, 22), alpha trunc(0.75·255) = 191.
  const RgbaImage solid = png("0x08000002");
  ASSERT_EQ(solid.width, 16);
  ASSERT_EQ(solid.height, 16);
  for (std::size_t i = 0; i < solid.rgba.size(); i += 4) {
    ASSERT_EQ(solid.rgba[i], 111);
    ASSERT_EQ(solid.rgba[i + 1], 57);
    ASSERT_EQ(solid.rgba[i + 2], 22);
    ASSERT_EQ(solid.rgba[i + 3], 191);
  }
}

TEST_F(CliTexture, ExtractErrors) {
  const std::string file = dir_.file("x.png");
  test::CliRun missing = test::run_cli("extract " + dat_ + " 0x08000004 --png " + file);
  EXPECT_EQ(missing.code, 1);
  EXPECT_NE(missing.err.find("0x05000099"), std::string::npos) << missing.err;
  test::CliRun palette = test::run_cli("extract " + dat_ + " 0x04000001 --png " + file);
  EXPECT_EQ(palette.code, 1);
  EXPECT_NE(palette.err.find("palette"), std::string::npos) << palette.err;
  EXPECT_EQ(test::run_cli("extract " + dat_ + " 0x06000001").code, 2);  // no output named
  EXPECT_EQ(test::run_cli("extract " + dat_ + " 0x06000001 --png a.png -o b.bin").code, 2);
  // The raw-bytes mode still works.
  test::CliRun raw = test::run_cli("extract " + dat_ + " 0x06000001 -o " + dir_.file("rs.bin"));
  EXPECT_EQ(raw.code, 0) << raw.err;
  EXPECT_EQ(test::read_bytes(dir_.file("rs.bin")).size(), 32u);
}

TEST_F(CliTexture, HighresFallbackForRenderSurfaces) {
  // A second dat holds 0x06000005 (1 × 1 R8G8B8 bytes 10 20 30 → (48, 32, 16)).
  DatWriter hi;
  hi.add(0x06000005u, encode_render_surface(RenderSurface{
                          0x06000005u, 0, 1, 1, PixelFormat::kR8G8B8, {0x10, 0x20, 0x30}, 0}));
  const std::string hi_dat = dir_.file("highres.dat");
  ASSERT_TRUE(hi.write(hi_dat).ok());
  const std::string file = dir_.file("hi.png");
  EXPECT_EQ(test::run_cli("extract " + dat_ + " 0x06000005 --png " + file).code, 1);
  test::CliRun r =
      test::run_cli("extract " + dat_ + " 0x06000005 --png " + file + " --highres " + hi_dat);
  ASSERT_EQ(r.code, 0) << r.err;
  auto img = read_png_rgba(file);
  ASSERT_TRUE(img.ok());
  EXPECT_EQ(img->rgba, (std::vector<std::uint8_t>{48, 32, 16, 255}));
}

TEST_F(CliTexture, ContactSheet) {
  const std::string file = dir_.file("sheet.png");
  test::CliRun r =
      test::run_cli("extract " + dat_ + " --contact-sheet " + file + " --sheet-tile 64");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("2 textures"), std::string::npos) << r.err;
  auto img = read_png_rgba(file);
  ASSERT_TRUE(img.ok());
  // Two textures: ceil(sqrt(2)) = 2 columns of 64 + 2·6 pixels, one row of 64 + 30 + 2·6.
  EXPECT_EQ(img->width, 2 * 76);
  EXPECT_EQ(img->height, 106);
  // The DXT1 texture (4 × 4, scaled × 16 into the first tile at (6, 6)): its top-left texel is
  // opaque blue.
  const std::size_t at = (static_cast<std::size_t>(6 + 8) * img->width + 6 + 8) * 4;
  EXPECT_EQ(img->rgba[at + 0], 0);
  EXPECT_EQ(img->rgba[at + 1], 0);
  EXPECT_EQ(img->rgba[at + 2], 255);
  EXPECT_EQ(test::run_cli("extract " + dat_ + " 0x06000001 --contact-sheet " + file).code, 2);
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
