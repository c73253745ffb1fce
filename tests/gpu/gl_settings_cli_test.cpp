// `render` with the settings and model parameters (docs/gpu.md "Command line", docs/sky.md
// "Command line"): the day group it reports, always-daylight giving the noon colour, an environs
// override's ambient, and a parameter the model does not read refused. Numbers worked out with
// python3 from the documented formulas (derivations beside each check).
#include <string>

#include "aclight/image.hpp"
#include "gpu/gl_test_support.hpp"
#include "support/cli_runner.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

#ifdef ACLIGHT_CLI
// Every pixel of the PNG at `path` is (r, g, b, 255).
long pixels_not(const std::string& path, int r, int g, int b) {
  auto img = read_png_rgba(path);
  if (!img) return -1;
  long bad = 0;
  for (std::size_t i = 0; i < img->rgba.size(); i += 4) {
    if (img->rgba[i] != r || img->rgba[i + 1] != g || img->rgba[i + 2] != b ||
        img->rgba[i + 3] != 255)
      ++bad;
  }
  return bad;
}

TEST(GlSettingsCli, AlwaysDaylightRendersTheNoonAndReportsTheDayGroup) {
  ACLIGHT_REQUIRE_GL(ctx);
  const std::string out = std::string(ACLIGHT_TEST_TMP) + "/always_daylight.png";
  // t 0.1 with always-daylight is lit from t 0.5: the retail truncated noon colour of a flat
  // vertex, (255, 232, 196) (derived in GlCliTests.FlatTopNoonIsTheRetailTruncatedNoonColour).
  const test::CliRun r = test::run_cli(
      "render builtin --terrain flat --view top --size 16x16 --blocks 1 --t 0.1 --group 0 --albedo "
      "white "
      "--always-daylight -o \"" +
      out + "\"");
  ASSERT_EQ(r.code, 0) << r.err;
  // A note on stderr, after "wrote FILE" (docs/cli.md "stdout and stderr").
  EXPECT_NE(r.err.find("lit at t 0.5, day group 0 \"Sunny\""), std::string::npos) << r.err;
  EXPECT_EQ(pixels_not(out, 255, 232, 196), 0);
}

TEST(GlSettingsCli, EnvironsAmbientOnFlatTerrain) {
  ACLIGHT_REQUIRE_GL(ctx);
  const std::string out = std::string(ACLIGHT_TEST_TMP) + "/environs.png";
  // Environs 1, settled: L = 0.4f, A = (150, 0, 0); noon sun S.z = 0.70845705, colour (250, 215,
  // 151). CLandBlockStruct::calc_lighting on N = (0, 0, 1): c = min(1, float(float(C/255)·S.z) +
  // float(L·A/255)) = (0.92986, 0.59733, 0.41952), bytes trunc(c·255) = (237, 152, 106).
  const test::CliRun r = test::run_cli(
      "render builtin --terrain flat --view top --size 16x16 --blocks 1 --t 0.5 --group 0 --albedo "
      "white "
      "--environs 1 -o \"" +
      out + "\"");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(pixels_not(out, 237, 152, 106), 0);
}

TEST(GlSettingsCli, AParameterTheModelDoesNotReadIsRefused) {
  const std::string out = std::string(ACLIGHT_TEST_TMP) + "/refused.png";
  const test::CliRun r =
      test::run_cli("render builtin --terrain flat --t 0.5 --ndotl-floor 0.2 -o \"" + out + "\"");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("--ndotl-floor: retail-terrain does not read it"), std::string::npos)
      << r.err;
  EXPECT_FALSE(read_png_rgba(out).ok());
}
#endif

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
