// The command line on the real driver (issue 5 "Done when"):
//   aclight render builtin --terrain flat --view top --t 0.5 --group 0 --model retail-terrain
//     --albedo white -o FILE.png
// gives an image whose every pixel is the retail truncated noon colour.
#include <cstdlib>
#include <string>

#include "aclight/load_region.hpp"
#include "aclight/synthetic.hpp"
#include "gpu/gl_test_support.hpp"
#include "support/cli_runner.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

#ifdef ACLIGHT_CLI
// The exit code of `aclight ARGS` (tests/support/cli_runner.hpp).
int cli_exit_code(const std::string& args) {
  return test::run_cli(args).code;
}

TEST(GlCliTests, FlatTopNoonIsTheRetailTruncatedNoonColour) {
  ACLIGHT_REQUIRE_GL(ctx);
  const std::string out = std::string(ACLIGHT_TEST_TMP) + "/flat_noon.png";
  ASSERT_EQ(cli_exit_code(
                "render builtin --terrain flat --view top --t 0.5 --group 0 --model retail-terrain "
                "--albedo white -o \"" +
                out + "\""),
            0);
  auto img = read_png_rgba(out);
  ASSERT_TRUE(img.ok()) << img.error().message;
  EXPECT_EQ(img->width, 768);
  EXPECT_EQ(img->height, 768);
  // Independent derivation (python3 from data/builtin_region.json and DayGroup::GetTimeOfDay,
  // SkyDesc::GetLighting, CLandBlockStruct::calc_lighting, docs/sky.md "Day groups, brackets,
  // lerps"; docs/lighting.md "retail-terrain", ACRender::landPolyDraw): t = 0.5 lies between
  // Sunny's keys 0.27 and 0.61, ratio = float(0.23/0.34) = 0.6764705777; ambient L = 0.35f, colours
  // (230,230,255) and sun (250,215,151) unchanged; bright = 0.7 + 0.1·ratio, pitch = float((20 +
  // 70·ratio)·π/180), S.z = float(bright·sin(pitch)) = 0.70845705. A flat vertex has N = (0,0,1):
  // N·S = S.z; per channel c = min(1, float(float(C/255)·S.z) + ambient) → R 1.0, G 0.9113.., B
  // 0.7707..; bytes trunc(c·255) = (255, 232, 196).
  long bad = 0;
  for (std::size_t i = 0; i < img->rgba.size(); i += 4) {
    if (img->rgba[i] != 255 || img->rgba[i + 1] != 232 || img->rgba[i + 2] != 196 ||
        img->rgba[i + 3] != 255)
      ++bad;
  }
  EXPECT_EQ(bad, 0) << "first pixel " << int(img->rgba[0]) << "," << int(img->rgba[1]) << ","
                    << int(img->rgba[2]);
  // The same colour from the library's CPU reference.
  auto snap = snapshot_at(builtin_region(), Moment{std::nullopt, 0.5f, 0});
  ASSERT_TRUE(snap.ok());
  const LightingModel m = LightingModel::preset(LightingModelKind::kRetailTerrain);
  EXPECT_EQ(to_rgba8(light_vertex(make_frame_lighting(snap->lighting(), m), Vec3{0, 0, 1})),
            (Rgba8{255, 232, 196, 255}));
}

TEST(GlCliTests, CompareWritesASideBySideImage) {
  ACLIGHT_REQUIRE_GL(ctx);
  const std::string out = std::string(ACLIGHT_TEST_TMP) + "/compare.png";
  ASSERT_EQ(
      cli_exit_code(
          "render builtin --blocks 2 --view perspective --size 320x180 --t 0.3 --group 0 --model "
          "retail-terrain --compare legacy-terrain -o \"" +
          out + "\""),
      0);
  auto img = read_png_rgba(out);
  ASSERT_TRUE(img.ok()) << img.error().message;
  EXPECT_GT(img->width, 2 * 320);
  EXPECT_GT(img->height, 180);
}

TEST(GlCliTests, RendersLandblocksFromACellDat) {
  ACLIGHT_REQUIRE_GL(ctx);
  const std::string dat = std::string(ACLIGHT_TEST_TMP) + "/world3x3.dat";
  SyntheticWorldOptions opt;
  opt.blocks_x = opt.blocks_y = 3;
  ASSERT_TRUE(write_synthetic_world(dat, opt).ok());
  const std::string out = std::string(ACLIGHT_TEST_TMP) + "/from_dat.png";
  ASSERT_EQ(cli_exit_code("render builtin --terrain \"" + dat +
                          "\" --block 0x0101 --blocks 2 --size 64x64 --t 0.5 "
                          "--group 0 -o \"" +
                          out + "\""),
            0);
  auto img = read_png_rgba(out);
  ASSERT_TRUE(img.ok()) << img.error().message;
  EXPECT_EQ(img->width, 64);
  // Blocks (2, 2) .. (3, 3) are partly outside the 3 x 3 world: a clean error naming the record.
  EXPECT_NE(cli_exit_code("render builtin --terrain \"" + dat +
                          "\" --block 0x0202 --blocks 2 --t 0.5 -o \"" + out + "\" 2>/dev/null"),
            0);
}

TEST(GlCliTests, BadArgumentsFailCleanly) {
  ACLIGHT_REQUIRE_GL(ctx);
  const std::string out = std::string(ACLIGHT_TEST_TMP) + "/bad.png";
  EXPECT_NE(cli_exit_code("render builtin --t 0.5 --model nonsense -o \"" + out + "\" 2>/dev/null"),
            0);
  EXPECT_NE(cli_exit_code("render builtin --t 0.5 --size 12 -o \"" + out + "\" 2>/dev/null"), 0);
  EXPECT_NE(cli_exit_code("render builtin --t 0.5 --block 0xZZ -o \"" + out + "\" 2>/dev/null"), 0);
  EXPECT_NE(cli_exit_code("render builtin --t 0.5 --blocks 300 -o \"" + out + "\" 2>/dev/null"), 0);
  EXPECT_NE(cli_exit_code("render builtin --t 0.5 --terrain /nonexistent.dat -o \"" + out +
                          "\" 2>/dev/null"),
            0);
  for (const char* flags :
       {"--eye 1,2,3", "--target 1,2,3", "--eye 1,2 --target 1,2,3", "--eye 1,2,3 --target 1,2,3",
        "--eye 1,2,x --target 0,0,0", "--eye 1,2,3 --target 0,0,0 --fov 180", "--fog maybe",
        "--sky retail", "--sky blue", "--lod some", "--eye 99999,0,10 --target 0,0,0",
        "--block 0x5050 --blocks 2 --eye 100,100,10 --target 0,0,0", "--albedo retail",
        "--albedo gold"}) {
    EXPECT_NE(cli_exit_code(std::string("render builtin --t 0.5 ") + flags + " -o \"" + out +
                            "\" 2>/dev/null"),
              0)
        << flags;
  }
}

TEST(GlCliTests, SkyNoneIsBlackAndGradientIsNot) {
  // The default, --sky none, is retail's black clear; --sky gradient (non-retail) paints the
  // background from the fog colour.
  ACLIGHT_REQUIRE_GL(ctx);
  const std::string out = std::string(ACLIGHT_TEST_TMP) + "/sky.png";
  const std::string base =
      "render builtin --blocks 2 --view perspective --size 64x36 --t 0.5 --group 0 -o \"" + out +
      "\"";
  for (const char* sky : {"", " --sky none", " --sky gradient"}) {
    ASSERT_EQ(cli_exit_code(base + sky), 0) << sky;
    auto img = read_png_rgba(out);
    ASSERT_TRUE(img.ok());
    const std::uint8_t* p = img->rgba.data();  // top-left pixel: sky
    if (std::string(sky) == " --sky gradient") {
      EXPECT_GT(p[0] + p[1] + p[2], 0) << sky;
    } else {
      EXPECT_EQ(p[0] + p[1] + p[2], 0) << sky;
    }
  }
}

TEST(GlCliTests, LodRetailDiffersFromFull) {
  // 11 × 11 builtin blocks around 0x5555: the rings coarsen the outer blocks (other slopes, other
  // colours); full resolution is the old picture.
  ACLIGHT_REQUIRE_GL(ctx);
  const std::string a = std::string(ACLIGHT_TEST_TMP) + "/lod_retail.png";
  const std::string b = std::string(ACLIGHT_TEST_TMP) + "/lod_full.png";
  const std::string base =
      "render builtin --block 0x5050 --blocks 11 --size 176x176 --t 0.3 --group 0 -o ";
  ASSERT_EQ(cli_exit_code(base + "\"" + a + "\" --lod retail"), 0);
  ASSERT_EQ(cli_exit_code(base + "\"" + b + "\" --lod full"), 0);
  auto ia = read_png_rgba(a), ib = read_png_rgba(b);
  ASSERT_TRUE(ia.ok() && ib.ok());
  long differ = 0;
  for (std::size_t i = 0; i < ia->rgba.size(); ++i) differ += ia->rgba[i] != ib->rgba[i];
  EXPECT_GT(differ, 1000);
  // The viewer's own block (the centre, 16 × 16 pixels) is the same in both.
  long centre = 0;
  for (int r = 81; r < 95; ++r)
    for (int c = 81; c < 95; ++c)
      for (int k = 0; k < 3; ++k) {
        const std::size_t i = (static_cast<std::size_t>(r) * 176 + c) * 4 + k;
        centre += ia->rgba[i] != ib->rgba[i];
      }
  EXPECT_EQ(centre, 0);
}

TEST(GlCliTests, EyeTargetLookStraightDownThroughRadialFog) {
  // Flat ground of blocks 0x2030.. (x from 192·0x20 = 6144, y from 192·0x30 = 9216), seen
  // straight down from 300 units over the middle of the 3 × 3 area at noon (Sunny: fog 150..2400,
  // retail-terrain, white albedo). Radial fog: the corners (d ≈ 380) are darker than the centre
  // (d = 300) by the formula, f(300) − f(380) = 80/2250 of the fogged difference; --fog off gives
  // the noon colour (255, 232, 196) everywhere.
  ACLIGHT_REQUIRE_GL(ctx);
  const std::string out = std::string(ACLIGHT_TEST_TMP) + "/eye_down.png";
  const std::string base =
      "render builtin --terrain flat --block 0x2030 --blocks 3 --eye 6432,9504,300 --target "
      "6432,9504,0 --size 96x96 --t 0.5 --group 0 --albedo white -o \"" +
      out + "\"";
  ASSERT_EQ(cli_exit_code(base + " --fog off"), 0);
  auto off = read_png_rgba(out);
  ASSERT_TRUE(off.ok()) << off.error().message;
  for (std::size_t i = 0; i < off->rgba.size(); i += 4) {
    ASSERT_EQ(off->rgba[i + 1], 232) << i / 4;
    ASSERT_EQ(off->rgba[i + 2], 196) << i / 4;
  }
  ASSERT_EQ(cli_exit_code(base), 0);
  auto on = read_png_rgba(out);
  ASSERT_TRUE(on.ok());
  const auto px = [&](int c, int r) {
    return &on->rgba[(static_cast<std::size_t>(r) * 96 + c) * 4];
  };
  // Centre: f = (2400 − 300.01)/2250 = 0.93334; blue 196·f + 220·(1 − f) = 197.6.
  EXPECT_NEAR(px(48, 48)[2], 197.6, 1.0);
  // The fog colour's green 200 is below 232: greener at the centre than at a corner.
  EXPECT_GT(px(48, 48)[1], px(0, 0)[1]);
  EXPECT_EQ(px(0, 0)[1], px(95, 95)[1]);  // symmetric about the centre
}

TEST(GlCliTests, PortalTexturesTheTerrainAndMissingImagesAreNamed) {
  // `synth assets` writes the builtin region's terrain images; with --portal the default albedo
  // is retail (docs/terrain-texture.md "Drawing"), a different picture from --albedo palette.
  ACLIGHT_REQUIRE_GL(ctx);
  const std::string dir = std::string(ACLIGHT_TEST_TMP) + "/textured_assets";
  ASSERT_EQ(cli_exit_code("synth assets -o \"" + dir + "\""), 0);
  const std::string a = std::string(ACLIGHT_TEST_TMP) + "/textured.png";
  const std::string b = std::string(ACLIGHT_TEST_TMP) + "/palette.png";
  const std::string base = "render builtin --blocks 1 --size 96x96 --t 0.5 --group 0 --portal \"" +
                           dir + "/client_portal.dat\" -o ";
  ASSERT_EQ(cli_exit_code(base + "\"" + a + "\""), 0);
  ASSERT_EQ(cli_exit_code(base + "\"" + b + "\" --albedo palette"), 0);
  auto ia = read_png_rgba(a), ib = read_png_rgba(b);
  ASSERT_TRUE(ia.ok() && ib.ok());
  long differ = 0, black = 0;
  for (std::size_t i = 0; i < ia->rgba.size(); i += 4) {
    differ += ia->rgba[i] != ib->rgba[i] || ia->rgba[i + 1] != ib->rgba[i + 1];
    black += ia->rgba[i] + ia->rgba[i + 1] + ia->rgba[i + 2] == 0;
  }
  EXPECT_GT(differ, 96 * 96 / 2);
  EXPECT_LT(black, 96 * 4);  // the top view is all terrain (the fill rule may leave an edge)
  // A dat without the terrain images (the cell dat): the error names the missing texture.
  const test::CliRun r = test::run_cli(
      "render builtin --blocks 1 --size 96x96 --t 0.5 --group 0 --sky none --portal \"" + dir +
      "/client_cell_1.dat\" -o \"" + a + "\"");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("0x05F000"), std::string::npos) << r.err;
}
#endif

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
