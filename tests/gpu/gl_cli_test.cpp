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
namespace {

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
  // Independent derivation (python3 from data/builtin_region.json and spec §2.4, §2.5, §4.9,
  // §4.10): t = 0.5 lies between Sunny's keys 0.27 and 0.61, ratio = float(0.23/0.34) =
  // 0.6764705777; ambient L = 0.35f, colours (230,230,255) and sun (250,215,151) unchanged;
  // bright = 0.7 + 0.1·ratio, pitch = float((20 + 70·ratio)·π/180), S.z = float(bright·sin(pitch))
  // = 0.70845705. A flat vertex has N = (0,0,1): N·S = S.z; per channel
  // c = min(1, float(float(C/255)·S.z) + ambient) → R 1.0, G 0.9113.., B 0.7707..;
  // bytes trunc(c·255) = (255, 232, 196).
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
}
#endif

}  // namespace
}  // namespace aclight
