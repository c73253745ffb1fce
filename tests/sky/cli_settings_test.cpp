// SkySettingsCli: `sky` and `light` with --environs, --always-daylight, --enclosed-cell and the
// model parameters (docs/sky.md "Command line"), and `sky --json`'s "time". Expected numbers are
// worked out with python3 from the documented formulas (derivations beside each check; the noon of
// Sunny is that of SkyCli.SkyJsonIsTheNoonOfSunny), never printed by the code.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "sky/fixtures.hpp"
#include "support/cli_runner.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

float as_float(const nlohmann::json& j) {
  return static_cast<float>(j.get<double>());
}

class SkySettingsCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!test::cli_built()) GTEST_SKIP() << "CLI not built: " << test::cli_path();
  }
};

TEST_F(SkySettingsCli, AlwaysDaylightIsTheNoonKeyframesWithTheRealFog) {
  // LScape::SetDay: GetLighting(0.5) of Sunny (level 0.35, ambient (230, 230, 255), sun (250, 215,
  // 151)); the fog of t 0.1, between the keys at 0.02 and 0.16 (0..400, blue trunc(35 + 5·0.08 /
  // 0.14) = 37); the sun object (window 0.16-0.94) hidden at 0.1.
  const test::CliRun r = test::run_cli("sky builtin --t 0.1 --group 0 --always-daylight --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(as_float(j["t"]), 0.5f);
  EXPECT_EQ(as_float(j["sky_t"]), 0.1f);
  EXPECT_FALSE(j.contains("time"));  // a day fraction alone: no server time was used
  EXPECT_EQ(j["day_group"], 0);
  EXPECT_EQ(test::bits(as_float(j["ambient_level"])), 0x3EB33333u);
  EXPECT_EQ(j["ambient_color"], nlohmann::json::array({230, 230, 255}));
  EXPECT_EQ(test::bits(as_float(j["sun"][0])), 0x3E9756F1u);
  EXPECT_EQ(test::bits(as_float(j["sun"][2])), 0x3F355D71u);
  EXPECT_EQ(j["sun_color"], nlohmann::json::array({250, 215, 151}));
  EXPECT_EQ(as_float(j["fog"]["min"]), 0.0f);
  EXPECT_EQ(as_float(j["fog"]["max"]), 400.0f);
  EXPECT_EQ(j["fog"]["color"], nlohmann::json::array({23, 23, 37}));
  EXPECT_EQ(j["sky_objects"][0]["visible"], false);
  EXPECT_EQ(j["settings"]["always_daylight"], true);
  EXPECT_EQ(j["settings"]["environs"], 0);
}

TEST_F(SkySettingsCli, EnvironsAndEnclosedCellWithTheServerTime) {
  // 14478210 s is t 0.5 of day 100 of year 15; group 0 forced. Environs 1
  // (CPlayerSystem::Handle_Admin__Environs), settled: level 0.4f, colour 0x64960000, fog 0..50
  // of 0x64960000; the object ambient float(|S|·0.2 + 0.4f) = 0x3F0DB41B from the noon sun.
  test::CliRun r = test::run_cli("sky builtin --time 14478210 --group 0 --environs 1 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["time"], 14478210.0);
  EXPECT_EQ(j["year"], 15);
  EXPECT_EQ(j["day"], 100);
  EXPECT_EQ(as_float(j["t"]), 0.5f);
  EXPECT_EQ(test::bits(as_float(j["ambient_level"])), 0x3ECCCCCDu);
  EXPECT_EQ(test::bits(as_float(j["ambient_level_raw"])), 0x3EB33333u);
  EXPECT_EQ(j["ambient_color"], nlohmann::json::array({150, 0, 0}));
  EXPECT_EQ(j["fog"]["enabled"], true);
  EXPECT_EQ(as_float(j["fog"]["max"]), 50.0f);
  EXPECT_EQ(j["fog"]["color"], nlohmann::json::array({150, 0, 0}));
  EXPECT_EQ(test::bits(as_float(j["object_ambient_intensity"])), 0x3F0DB41Bu);
  EXPECT_EQ(j["object_ambient_color"], nlohmann::json::array({150, 0, 0}));
  EXPECT_EQ(j["settings"]["environs"], 1);

  // CellManager::ChangePosition into an enclosed cell: SetWorldAmbientLight(0.2f, 0xFFFFFFFF).
  r = test::run_cli("sky builtin --t 0.5 --group 0 --enclosed-cell --json");
  ASSERT_EQ(r.code, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(test::bits(as_float(j["object_ambient_intensity"])), 0x3E4CCCCDu);
  EXPECT_EQ(j["object_ambient_color"], nlohmann::json::array({255, 255, 255}));
  EXPECT_EQ(test::bits(as_float(j["ambient_level"])), 0x3EB33333u);  // the landscape unchanged

  // The text names the day group and the time used.
  r = test::run_cli("sky builtin --time 14478210 --environs 3");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("time 14478210.0, year 15, day 100, day group 10 \"Clear\""),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("environs 3"), std::string::npos);
}

TEST_F(SkySettingsCli, LightEnclosedCellIsTheDocumentedAmbient) {
  // retail-object in an enclosed cell, the normal facing away from the sun (D3D's max(0, N·L) =
  // 0): the colour is the D3DRS_AMBIENT bytes of SetWorldAmbientLight(0.2, white), (51, 255, 255)
  // red-only, (51, 51, 51) with every channel scaled; 51·float(1/255) = 0x3E4CCCCE.
  test::CliRun r = test::run_cli(
      "light builtin --t 0.5 --group 0 --normal 0,0,-1 --model retail-object --enclosed-cell "
      "--json");
  ASSERT_EQ(r.code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["rgb8"], nlohmann::json::array({51, 255, 255}));
  EXPECT_EQ(test::bits(as_float(j["rgb"][0])), 0x3E4CCCCEu);
  EXPECT_EQ(j["settings"]["enclosed_cell"], true);
  EXPECT_EQ(j["day_group_name"], "Sunny");
  r = test::run_cli(
      "light builtin --t 0.5 --group 0 --normal 0,0,-1 --model retail-object --enclosed-cell "
      "--red-only-ambient off --json");
  ASSERT_EQ(r.code, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["rgb8"], nlohmann::json::array({51, 51, 51}));
  EXPECT_EQ(j["red_only_ambient"], false);
}

TEST_F(SkySettingsCli, LightModelParameters) {
  // seed at the noon of Sunny, N = (0, 0, −1): d = max(−S.z, 0.5) = 0.5; level = float(0.35 +
  // |S|·0) = 0.35; c = min(1, float(float(C/255)·0.5) + float(float(A/255)·0.35)) per channel:
  // 0x3F4E4E4F, 0x3F3CBCBE, 0x3F256566, bytes (205, 188, 164).
  test::CliRun r = test::run_cli(
      "light builtin --t 0.5 --group 0 --normal 0,0,-1 --model seed --ndotl-floor 0.5 "
      "--sun-ambient-scale 0 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(test::bits(as_float(j["rgb"][0])), 0x3F4E4E4Fu);
  EXPECT_EQ(test::bits(as_float(j["rgb"][1])), 0x3F3CBCBEu);
  EXPECT_EQ(test::bits(as_float(j["rgb"][2])), 0x3F256566u);
  EXPECT_EQ(j["rgb8"], nlohmann::json::array({205, 188, 164}));
  EXPECT_EQ(as_float(j["ndotl_floor"]), 0.5f);
  EXPECT_EQ(as_float(j["sun_ambient_scale"]), 0.0f);

  // legacy-terrain with a baked ambient (0.1, 0.2, 0.3), N = (0, 0, −1): d = max(N·Ŝ, 0.08) =
  // 0.08; c = float(float(float(C/255)·|S|)·0.08f) + baked, |S| = 0x3F448484, no clamp:
  // 0x3E240D77, 0x3E80E91E, 0x3EAC3816.
  r = test::run_cli(
      "light builtin --t 0.5 --group 0 --normal 0,0,-1 --model legacy-terrain "
      "--baked-ambient 0.1,0.2,0.3 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(test::bits(as_float(j["rgb"][0])), 0x3E240D77u);
  EXPECT_EQ(test::bits(as_float(j["rgb"][1])), 0x3E80E91Eu);
  EXPECT_EQ(test::bits(as_float(j["rgb"][2])), 0x3EAC3816u);
  EXPECT_EQ(j["baked_ambient"].size(), 3u);
}

TEST_F(SkySettingsCli, BadSettingsAreUsageErrorsNamingTheOption) {
  struct Case {
    const char* args;
    const char* message;
  };
  const Case cases[] = {
      {"sky builtin --t 0.5 --environs abc", "--environs: 'abc' is not an integer"},
      {"sky builtin --t 0.5 --environs 101", "--environs: 101 changes sounds only"},
      {"sky builtin --t 0.5 --environs 7", "--environs: 7 is not an option"},
      {"light builtin --t 0.5 --normal 0,0,1 --model retail-terrain --ndotl-floor 0.1",
       "--ndotl-floor: retail-terrain does not read it"},
      {"light builtin --t 0.5 --normal 0,0,1 --model seed --ndotl-floor x",
       "--ndotl-floor: 'x' is not a finite number"},
      {"light builtin --t 0.5 --normal 0,0,1 --model retail-object --sun-ambient-scale 1",
       "--sun-ambient-scale: retail-object does not read it"},
      {"light builtin --t 0.5 --normal 0,0,1 --model retail-object --red-only-ambient yes",
       "--red-only-ambient: on or off"},
      {"light builtin --t 0.5 --normal 0,0,1 --model legacy-mesh --baked-ambient 1,2",
       "--baked-ambient: '1,2' is not R,G,B"},
      {"light builtin --t 0.5 --normal 0,0,1 --model seed --enclosed-cell",
       "--enclosed-cell: seed does not read it"},
  };
  for (const Case& c : cases) {
    const test::CliRun r = test::run_cli(c.args);
    EXPECT_EQ(r.code, 2) << c.args;
    EXPECT_TRUE(r.out.empty()) << c.args;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << ": " << r.err;
  }
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
