// SkyCli: the `time`, `sky`, `light` and `curves` subcommands run as a user would, their JSON
// checked against values derived from the documented behaviour with python3 (see the other suites
// for the derivations; the terrain colour follows CLandBlockStruct::calc_lighting (docs/lighting.md
// "retail-terrain") step by step).
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "sky/fixtures.hpp"
#include "support/cli_runner.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

float as_float(const nlohmann::json& j) {
  return static_cast<float>(j.get<double>());
}

class SkyCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!test::cli_built()) GTEST_SKIP() << "CLI not built: " << test::cli_path();
  }
};

TEST_F(SkyCli, SkyJsonIsTheNoonOfSunny) {
  const test::CliRun r = test::run_cli("sky builtin --t 0.5 --group 0 --json");
  ASSERT_EQ(r.code, 0);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(as_float(j["t"]), 0.5f);
  EXPECT_EQ(j["year"], 10);
  EXPECT_EQ(j["day"], 0);
  EXPECT_EQ(j["day_group"], 0);
  EXPECT_EQ(j["day_group_name"], "Sunny");
  EXPECT_EQ(test::bits(as_float(j["ambient_level"])), 0x3EB33333u);
  EXPECT_EQ(test::bits(as_float(j["ambient_level_raw"])), 0x3EB33333u);
  EXPECT_EQ(j["ambient_color"], nlohmann::json::array({230, 230, 255}));
  // Floats read back to the same float bits.
  EXPECT_EQ(test::bits(as_float(j["sun"][0])), 0x3E9756F1u);
  EXPECT_EQ(test::bits(as_float(j["sun"][1])), 0x23A6EFEFu);
  EXPECT_EQ(test::bits(as_float(j["sun"][2])), 0x3F355D71u);
  EXPECT_EQ(j["sun_color"], nlohmann::json::array({250, 215, 151}));
  EXPECT_EQ(j["fog"]["enabled"], true);
  EXPECT_EQ(as_float(j["fog"]["min"]), 150.0f);
  EXPECT_EQ(as_float(j["fog"]["max"]), 2400.0f);
  EXPECT_EQ(j["fog"]["color"], nlohmann::json::array({195, 200, 220}));
  ASSERT_EQ(j["sky_objects"].size(), 7u);
  EXPECT_EQ(j["sky_objects"][0]["gfx_id"], 0x01001348);
  EXPECT_EQ(test::bits(as_float(j["sky_objects"][0]["rotation"])), 0x42970691u);
  EXPECT_EQ(j["sky_objects"][1]["gfx_id"], 0);
}

TEST_F(SkyCli, TimeJson) {
  // 14478210 s: year 15, day 100, season 3, hour 8 Midsong, t 0.5; builtin has Dereth's 20 groups:
  // x = hash(100, 360, 15) = 0x8200928A (python3, SkyDesc::CalcPresentDayGroup, docs/sky.md "Day
  // groups, brackets, lerps"), (x·20) >> 32 = 10, "Clear".
  const test::CliRun r = test::run_cli("time builtin --time 14478210 --json");
  ASSERT_EQ(r.code, 0);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["year"], 15);
  EXPECT_EQ(j["day"], 100);
  EXPECT_EQ(j["season"], 3);
  EXPECT_EQ(j["week_day"], 0);
  EXPECT_EQ(j["hour"], 8);
  EXPECT_EQ(j["hour_name"], "Midsong");
  EXPECT_EQ(as_float(j["t"]), 0.5f);
  EXPECT_EQ(j["day_group"], 10);
  EXPECT_EQ(j["day_group_name"], "Clear");
  EXPECT_EQ(j["date"], "Leafdawning 11, 15 P.Y.");
}

TEST_F(SkyCli, LightJsonRetailTerrainStraightUp) {
  // Noon of Sunny, N = (0, 0, 1): dot = Sz = 0.70845705; r = min(1, float(250/255·dot +
  // 0.35·230/255)) = 1; g = float(float(215/255)·dot + float(230/255)·0.35) = 0x3F69BB36; b =
  // 0x3F44FF1D; bytes trunc(·255) = 255, 232, 196.
  const test::CliRun r =
      test::run_cli("light builtin --t 0.5 --group 0 --normal 0,0,1 --model retail-terrain --json");
  ASSERT_EQ(r.code, 0);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(as_float(j["rgb"][0]), 1.0f);
  EXPECT_EQ(test::bits(as_float(j["rgb"][1])), 0x3F69BB36u);
  EXPECT_EQ(test::bits(as_float(j["rgb"][2])), 0x3F44FF1Du);
  EXPECT_EQ(j["rgb8"], nlohmann::json::array({255, 232, 196}));
}

TEST_F(SkyCli, BadArgumentsAreUsageErrors) {
  EXPECT_EQ(test::run_cli("sky builtin --json").code, 2);  // neither --time nor --t
  EXPECT_EQ(test::run_cli("sky builtin --t 0.5 --time 3 --json").code, 2);  // both
  EXPECT_EQ(test::run_cli("sky builtin --t zero --json").code, 2);
  EXPECT_EQ(test::run_cli("light builtin --t 0.5 --normal 0,0 --model retail-terrain").code, 2);
  EXPECT_EQ(test::run_cli("light builtin --t 0.5 --normal 0,0,1 --model nope").code, 2);
  EXPECT_EQ(test::run_cli("sky builtin --t 0.5 --group 20").code, 1);  // the region has 20 groups
  EXPECT_EQ(test::run_cli("sky /nonexistent/region.json --t 0.5").code, 1);
  EXPECT_TRUE(
      test::run_cli("sky builtin --t 0.5 --group 20 --json").out.empty());  // nothing on stdout
}

TEST_F(SkyCli, CurvesWritesAPng) {
  const std::filesystem::path out =
      std::filesystem::path(ACLIGHT_BINARY_DIR) / "tests" / "sky" / "curves_test.png";
  std::filesystem::remove(out);
  ASSERT_EQ(test::run_cli("curves builtin --group 0 --width 900 -o " + out.string()).code, 0);
  std::ifstream in(out, std::ios::binary);
  std::array<unsigned char, 24> head{};
  in.read(reinterpret_cast<char*>(head.data()), head.size());
  ASSERT_TRUE(in);
  EXPECT_EQ(std::memcmp(head.data(), "\x89PNG\r\n\x1a\n", 8), 0);
  const unsigned width = (head[16] << 24) | (head[17] << 16) | (head[18] << 8) | head[19];
  EXPECT_EQ(width, 900u);
  EXPECT_FALSE(std::filesystem::exists(out.string() + ".tmp"));
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
