// SweepCli: `aclight sweep` (docs/sky.md "sweep", issue 15) run as a user would. Its rows must be
// `sky --json` at the same t (both programs run here); the sun angles are checked against
// python3 evaluations of SkyDesc::GetLighting's lerp (docs/sky.md "Day groups, brackets, lerps")
// on the builtin region's keyframes; the day group of a calendar day against the python3 value
// SkyCli.TimeJson uses.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "support/cli_runner.hpp"
#include "support/sanitizer_build.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

class SweepCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!test::cli_built()) GTEST_SKIP() << "CLI not built: " << test::cli_path();
  }
};

nlohmann::json run_json(const std::string& args) {
  const test::CliRun r = test::run_cli(args);
  EXPECT_EQ(r.code, 0) << args << "\n" << r.err;
  if (r.code != 0) return nullptr;
  return nlohmann::json::parse(r.out);
}

// Every key of `sky --json` but sky_objects (and those in `skip`) is in the row, equal.
void expect_row_is_sky(const nlohmann::json& row, const nlohmann::json& sky,
                       const std::vector<std::string>& skip = {}) {
  for (const auto& [key, value] : sky.items()) {
    if (key == "sky_objects") continue;
    if (std::find(skip.begin(), skip.end(), key) != skip.end()) continue;
    ASSERT_TRUE(row.contains(key)) << key;
    EXPECT_EQ(row[key], value) << key << " at t " << row["t"];
  }
  EXPECT_FALSE(row.contains("sky_objects"));
  EXPECT_EQ(row.size(), sky.size() - 1 + 2);  // less sky_objects, plus sun_heading and sun_pitch
}

TEST_F(SweepCli, RowsAreSkyJsonAtTheSameT) {
  const nlohmann::json j =
      run_json("sweep builtin --group 0 --from 0.25 --to 0.75 --step 0.125 --json");
  ASSERT_TRUE(j.is_object());
  EXPECT_EQ(j["region"], "Dereth");
  EXPECT_EQ(j["day_group"], 0);
  EXPECT_EQ(j["day_group_name"], "Sunny");
  ASSERT_EQ(j["rows"].size(), 5u);  // 0.25, 0.375, 0.5, 0.625, 0.75
  const double ts[] = {0.25, 0.375, 0.5, 0.625, 0.75};
  for (std::size_t i = 0; i < 5; ++i) {
    const nlohmann::json& row = j["rows"][i];
    EXPECT_EQ(row["t"].get<double>(), ts[i]);
    const nlohmann::json sky = run_json("sky builtin --group 0 --t " + row["t"].dump() + " --json");
    ASSERT_TRUE(sky.is_object());
    expect_row_is_sky(row, sky);
  }
  // Sunny's keys 0.27f (heading 90, pitch 20) → 0.61f (90, 90): at t = 0.5 the float ratio
  // float((0.5 − 0.27f)/(0.61f − 0.27f)) = 0.6764705777168274, pitch 70·r + 20 =
  // 67.35294044017792 (python3). At 0.75, keys 0.611f (270, 90) → 0.84f (270, 20):
  // r = 0.606986939907074, pitch −70·r + 90 = 47.51091420650482.
  EXPECT_EQ(j["rows"][2]["sun_heading"].get<double>(), 90.0);
  EXPECT_NEAR(j["rows"][2]["sun_pitch"].get<double>(), 67.35294044017792, 1e-12);
  EXPECT_EQ(j["rows"][4]["sun_heading"].get<double>(), 270.0);
  EXPECT_NEAR(j["rows"][4]["sun_pitch"].get<double>(), 47.51091420650482, 1e-12);
}

TEST_F(SweepCli, DayPicksThatDaysGroup) {
  // Year 15, day 100 of the builtin calendar is day group 10 "Clear" (python3, SkyCli.TimeJson).
  const nlohmann::json j = run_json(
      "sweep builtin --day 100 --year 15 --from 0.5 --to 0.6 "
      "--step 0.1 --json");
  ASSERT_TRUE(j.is_object());
  EXPECT_EQ(j["day_group"], 10);
  EXPECT_EQ(j["day_group_name"], "Clear");
  ASSERT_EQ(j["rows"].size(), 2u);
  for (const nlohmann::json& row : j["rows"]) {
    EXPECT_EQ(row["year"], 15);
    EXPECT_EQ(row["day"], 100);
    const nlohmann::json sky =
        run_json("sky builtin --group 10 --t " + row["t"].dump() + " --json");
    ASSERT_TRUE(sky.is_object());
    expect_row_is_sky(row, sky, {"year", "day"});
  }
  // Without --year, the zero year: day 0 of it is the group `sky --t` (no --group) uses.
  const nlohmann::json d0 = run_json("sweep builtin --day 0 --from 0.5 --to 0.5 --json");
  const nlohmann::json sky = run_json("sky builtin --t 0.5 --json");
  ASSERT_TRUE(d0.is_object() && sky.is_object());
  expect_row_is_sky(d0["rows"][0], sky);
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) out.push_back(cell);
  return out;
}

TEST_F(SweepCli, CsvHeaderAndRows) {
  // The default grid: t = 0, 0.01, ..., 1: 101 rows and the header.
  test::CliRun r = test::run_cli("sweep builtin --group 0 --csv");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(lines(r.out).size(), 102u);

  r = test::run_cli("sweep builtin --group 0 --step 0.25 --csv");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::vector<std::string> text = lines(r.out);
  ASSERT_EQ(text.size(), 6u);  // header, t = 0, 0.25, 0.5, 0.75, 1
  const std::vector<std::string> header = cells(text[0]);
  // The columns are sky --json's names flattened (docs/sky.md "sweep"), in its order.
  const std::vector<std::string> expected = {"t",
                                             "year",
                                             "day",
                                             "day_group",
                                             "ambient_level",
                                             "ambient_level_raw",
                                             "ambient_color_r",
                                             "ambient_color_g",
                                             "ambient_color_b",
                                             "sun_x",
                                             "sun_y",
                                             "sun_z",
                                             "dir_bright",
                                             "sun_color_r",
                                             "sun_color_g",
                                             "sun_color_b",
                                             "object_ambient_intensity",
                                             "fog_enabled",
                                             "fog_min",
                                             "fog_max",
                                             "fog_color_r",
                                             "fog_color_g",
                                             "fog_color_b",
                                             "sun_heading",
                                             "sun_pitch"};
  std::size_t at = 0;
  for (const std::string& name : expected) {
    auto it = std::find(header.begin() + static_cast<std::ptrdiff_t>(at), header.end(), name);
    ASSERT_NE(it, header.end()) << name << " missing or out of order in " << text[0];
    at = static_cast<std::size_t>(it - header.begin()) + 1;
  }
  EXPECT_EQ(header.front(), "t");
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const char* ts[] = {"0.0", "0.25", "0.5", "0.75", "1.0"};
  for (std::size_t i = 1; i < text.size(); ++i) {
    const std::vector<std::string> row = cells(text[i]);
    ASSERT_EQ(row.size(), header.size()) << text[i];
    EXPECT_EQ(row[0], ts[i - 1]);
  }
  // Noon of Sunny (SkyCli.SkyJsonIsTheNoonOfSunny): fog 150 .. 2400, colour (195, 200, 220),
  // sun colour (250, 215, 151); the pitch as above.
  const std::vector<std::string> noon = cells(text[3]);
  EXPECT_EQ(noon[column("fog_enabled")], "true");
  EXPECT_EQ(std::stod(noon[column("fog_min")]), 150.0);
  EXPECT_EQ(std::stod(noon[column("fog_max")]), 2400.0);
  EXPECT_EQ(noon[column("fog_color_r")] + " " + noon[column("fog_color_g")] + " " +
                noon[column("fog_color_b")],
            "195 200 220");
  EXPECT_EQ(noon[column("sun_color_r")] + " " + noon[column("sun_color_g")] + " " +
                noon[column("sun_color_b")],
            "250 215 151");
  EXPECT_NEAR(std::stod(noon[column("sun_pitch")]), 67.35294044017792, 1e-12);
  EXPECT_EQ(noon[column("day_group_name")], "\"Sunny\"");
}

TEST_F(SweepCli, BadArguments) {
  struct Case {
    const char* args;
    int code;
    const char* message;
  };
  const Case cases[] = {
      {"builtin --json", 2, "--group"},                    // neither --group nor --day
      {"builtin --group 0 --day 3 --json", 2, "--group"},  // both
      {"builtin --group 0", 2, "--json"},                  // no format
      {"builtin --group 0 --json --csv", 2, "--json"},     // both formats
      {"builtin --group 0 --year 3 --json", 2, "--year"},  // --year without --day
      {"builtin --group 0 --json --from 1.5", 2, "--from: '1.5'"},
      {"builtin --group 0 --json --from -0.1", 2, "--from: '-0.1'"},
      {"builtin --group 0 --json --to 2", 2, "--to: '2'"},
      {"builtin --group 0 --json --from 0.8 --to 0.2", 2, "before --from"},
      {"builtin --group 0 --json --step 0", 2, "--step: '0'"},
      {"builtin --group 0 --json --step -0.5", 2, "--step: '-0.5'"},
      {"builtin --group 0 --json --step nan", 2, "--step: 'nan'"},
      {"builtin --group 0 --json --step 1e-5", 2, "more than 10001 rows"},
      {"builtin --group x --json", 2, "--group: 'x'"},
      {"builtin --day -1 --json", 2, "--day: '-1'"},
      {"builtin --day 2.5 --json", 2, "--day: '2.5'"},
      {"builtin --group 20 --json", 1, "day group 20 out of range"},  // the region has 20
      {"builtin --day 360 --json", 1, "360 days a year"},
      {"/nonexistent/region.json --group 0 --json", 1, "/nonexistent/region.json"},
  };
  for (const Case& c : cases) {
    const test::CliRun r = test::run_cli(std::string("sweep ") + c.args);
    EXPECT_EQ(r.code, c.code) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << c.args;
  }
  // The largest grid allowed: a step of 1e-4 over the day, 10001 rows. (Release build only: the
  // sanitizer build's CLI runs at -O0, and the 101-row tables above run the same code.)
  if (test::kSanitizerBuild) return;
  const test::CliRun r = test::run_cli("sweep builtin --group 0 --step 0.0001 --csv");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(lines(r.out).size(), 10002u);
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
