// BadInput: every bad input of issue 15 as a user types it, command line → exit code and a
// fragment of the message, with nothing on stdout and nothing written to the output path
// (docs/cli.md "Exit codes", "Bad input"). Usage errors exit 2, data errors 1.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "aclight/aclight.h"
#include "aclight/image.hpp"
#include "aclight/json.hpp"
#include "aclight/load_region.hpp"
#include "support/cli_runner.hpp"
#include "support/temp_dir.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

std::string quoted(const std::string& s) {
  return "'" + s + "'";
}

void write_text(const std::string& path, const std::string& text) {
  test::write_bytes(path, std::vector<std::uint8_t>(text.begin(), text.end()));
}

class BadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!test::cli_built()) GTEST_SKIP() << "CLI not built: " << test::cli_path();
    std::filesystem::create_directory(dir_.file("a_dir"));
    // The -o target's directory exists, so a command that did write would succeed.
    std::filesystem::create_directory(dir_.file("out"));
    write_text(dir_.file("empty.dat"), "");
    RgbaImage png;
    png.width = png.height = 2;
    png.rgba.assign(16, 0x80);
    ASSERT_TRUE(write_png_rgba(dir_.file("picture.png"), png).ok());
    // The builtin region with one typo (amb_colour) and one keyframe without its begin.
    nlohmann::ordered_json j = nlohmann::ordered_json::parse(region_to_json(builtin_region()));
    auto& keys = j["sky"]["day_groups"][0]["sky_times"];
    keys[2]["amb_colour"] = keys[2]["amb_color"];
    keys[2].erase("amb_color");
    write_text(dir_.file("typo.json"), j.dump(1));
    nlohmann::ordered_json k = nlohmann::ordered_json::parse(region_to_json(builtin_region()));
    k["sky"]["day_groups"][0]["sky_times"][1].erase("begin");
    write_text(dir_.file("nobegin.json"), k.dump(1));
  }
  std::string path(const std::string& name) const { return quoted(dir_.file(name)); }
  // The scratch directory, without a trailing '/'.
  std::string root() const { return std::filesystem::path(dir_.file("x")).parent_path().string(); }
  test::TempDir dir_;
};

struct Row {
  std::string args;      // after `aclight`; {D} the scratch directory
  int code;              // expected exit code
  std::string fragment;  // expected in stderr
};

std::string expand(std::string s, const std::string& dir) {
  for (std::size_t at; (at = s.find("{D}")) != std::string::npos;) s.replace(at, 3, dir);
  return s;
}

// Each row: the exit code, the message fragment, an empty stdout, no file at the -o path.
void check_rows(const std::vector<Row>& rows, const std::string& dir) {
  for (const Row& row : rows) {
    const std::string args = expand(row.args, dir);
    SCOPED_TRACE("aclight " + args);
    const test::CliRun r = test::run_cli(args);
    EXPECT_FALSE(r.signalled);
    EXPECT_EQ(r.code, row.code) << r.err;
    EXPECT_NE(r.err.find(expand(row.fragment, dir)), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_FALSE(std::filesystem::exists(dir + "/out/result"));
  }
}

TEST_F(BadInput, RegionArgumentsSayWhatTheyAreAndWhatWasExpected) {
  const std::string expected = "expected a client_portal.dat, a region JSON file";
  check_rows(
      {
          // Was std::bad_alloc.
          {"sky {D}/a_dir --t 0.5", 1, "{D}/a_dir: is a directory, not a region"},
          {"sky {D}/a_dir --t 0.5", 1, expected},
          {"time {D}/a_dir --time 0", 1, "is a directory"},
          {"region {D}/a_dir -o {D}/out/result", 1, "is a directory"},
          // Were JSON parse errors.
          {"sky {D}/empty.dat --t 0.5", 1, "empty.dat: empty file"},
          {"sky {D}/picture.png --t 0.5", 1, "picture.png: a PNG image, not a region"},
          {"light {D}/picture.png --t 0.5 --normal 0,0,1 --model seed", 1, "a PNG image"},
          {"sky {D}/missing.json --t 0.5", 1, "missing.json: no such file"},
          // Region JSON: the typo and the missing key, by JSON path.
          {"sky {D}/typo.json --t 0.5", 1,
           "sky.day_groups[0].sky_times[2].amb_colour: unknown key (did you mean \"amb_color\"?)"},
          {"sky {D}/nobegin.json --t 0.5", 1,
           "sky.day_groups[0].sky_times[1].begin: missing required key"},
          {"region {D}/typo.json -o {D}/out/result", 1, "amb_colour: unknown key"},
          {"curves {D}/nobegin.json -o {D}/out/result", 1, "begin: missing required key"},
      },
      root());
}

TEST_F(BadInput, UsageErrorsExit2AndNameTheOption) {
  check_rows(
      {
          // Moments: t in [0, 1], |server time| <= 1e12 s (docs/sky.md "Command line").
          {"sky builtin --t 1.5", 2, "--t: 1.5 is outside the day fraction range [0, 1]"},
          {"sky builtin --t -0.1", 2, "--t: -0.1 is outside the day fraction range [0, 1]"},
          {"light builtin --t 1.0000001 --normal 0,0,1 --model seed", 2, "--t: 1.0000001"},
          {"sky builtin --time 1e300", 2, "--time: 1e300 is outside the server time range"},
          {"time builtin --time 1e300", 2, "[-1e12, 1e12] seconds"},
          {"time builtin --time -1.5e12", 2, "--time: -1.5e12 is outside"},
          {"curves builtin --time 1e300 -o {D}/out/result", 2, "--time: 1e300"},
          {"sky builtin --t nan", 2, "--t: 'nan' is not a finite number"},
          // A usage error wins over bad data: nothing is read.
          {"sky {D}/a_dir --t 2", 2, "--t: 2 is outside"},
          {"relight-world --synthetic builtin --t 2", 2, "--t: 2 is outside"},
          // Subcommands and options by name.
          {"skyy", 2, "unknown subcommand 'skyy' (did you mean 'sky'?)"},
          {"skyy", 2, "the subcommands are: bake"},
          {"frobnicate builtin", 2, "unknown subcommand 'frobnicate'; the subcommands are:"},
          {"sky builtin --tt 0.5", 2, "aclight sky: unknown option '--tt' (did you mean --t?)"},
          {"time builtin --time 0 --jsno", 2, "unknown option '--jsno' (did you mean --json?)"},
          // Other usage errors of the subcommands.
          {"region builtin --encode", 2, "--encode needs -o FILE"},
          {"curves builtin --width 10 -o {D}/out/result", 2, "--width must be in [600, 8000]"},
          {"light builtin --t 0.5 --normal 0,0,1 --model nope", 2, "--model: unknown model"},
          {"light builtin --t 0.5 --normal 0,1 --model seed", 2, "--normal:"},
          {"sky builtin --t 0.5 --group x", 2, "--group: 'x' is not a day group index"},
          {"sky", 2, "REGION is required"},
      },
      root());
}

// The convention across the other subcommands (docs/cli.md "Exit codes"): an unparsable id, an
// unknown word or a value out of range is usage (2); an unreadable or wrong file is data (1).
TEST_F(BadInput, EverySubcommandFollowsTheConvention) {
  check_rows(
      {
          {"info {D}/a_dir", 1, "{D}/a_dir: not a regular file"},
          {"ls {D}/picture.png", 1, "shorter than a dat header"},
          {"ls {D}/empty.dat --type Foo", 2, "--type \"Foo\" is not a record type"},
          {"extract {D}/empty.dat zz -o {D}/out/result", 2, "ID \"zz\" is not a 32-bit hex"},
          {"extract {D}/empty.dat 0x1 -o {D}/out/result", 1, "shorter than a dat header"},
          {"show {D}/empty.dat zz", 2, "ID \"zz\""},
          {"pack -o {D}/out/result bad", 2, "\"bad\" is not ID:FILE"},
          {"synth world -o {D}/out/result --blocks 0", 2, "--blocks must be in [1, 255]"},
          {"synth nope -o {D}/out/result", 2, "KIND must be world, region or assets"},
          {"check {D}/picture.png --jobs 0", 2, "--jobs: Value 0 not in range 1 to 256"},
          {"check {D}/a_dir", 1, "not a regular file"},
          {"diff {D}/picture.png {D}/missing.png", 1, "missing.png"},
          {"bake {D}/empty.dat zz --portal {D}/empty.dat", 2, "CELL: expected 0xXXYYNNNN"},
          {"terrain-texture builtin", 2, "give --pcode 0x... or --landblock CELL.dat 0xXXYY"},
          {"relight-world a b c --t 0.5", 2, "relight-world takes CELL.dat REGION"},
          {"curves builtin --group 99 -o {D}/out/result", 1, "day group 99 out of range"},
          {"time builtin", 2, "--time is required"},
          {"version --x", 2, "aclight version: unknown option '--x'"},
      },
      root());
}

// --blocks: one range check, 1..64 (validate_terrain_area, docs/gpu.md "Command line"), at
// parse time for every value; render and view exist only in builds with the GL renderer.
TEST_F(BadInput, RenderBlocksHaveOneRange) {
  if (test::run_cli("render --help").code != 0) GTEST_SKIP() << "render is not built";
  check_rows(
      {
          {"render builtin --t 0.5 --blocks 0 -o {D}/out/result", 2,
           "--blocks: Value 0 not in range 1 to 64"},
          {"render builtin --t 0.5 --blocks -3 -o {D}/out/result", 2,
           "--blocks: Value -3 not in range 1 to 64"},
          {"render builtin --t 0.5 --blocks 1000 -o {D}/out/result", 2,
           "--blocks: Value 1000 not in range 1 to 64"},
          {"render builtin --t 1.5 -o {D}/out/result", 2, "--t: 1.5 is outside"},
          {"render builtin --t 0.5 --view side -o {D}/out/result", 2, "--view: top or perspective"},
          {"render builtin --t 0.5 --size 4x4 -o {D}/out/result", 2, "--size:"},
          {"render builtin --t 0.5 --block 0xFFFF --blocks 4 -o {D}/out/result", 2,
           "leave the 255 x 255 grid"},
          {"render builtin --t 0.5 --model nope -o {D}/out/result", 2, "unknown model"},
          {"render {D}/a_dir --t 0.5 -o {D}/out/result", 1, "is a directory"},
          {"render --cell zz --portal p.dat --cell-dat c.dat -o {D}/out/result", 2,
           "--cell: expected 0xXXYYNNNN"},
          {"view builtin --port 70000", 2, "--port: 0..65535"},
      },
      root());
}

// --lenient keeps the struct defaults: the keyframe whose amb_color was mistyped is white
// (SkyTimeOfDay's default 0xFFFFFFFF), exactly at its own begin (lerp factor 0).
TEST_F(BadInput, LenientKeepsTheDefaults) {
  const float begin = builtin_region().sky->day_groups[0].sky_times[2].begin;
  const test::CliRun r = test::run_cli("sky " + path("typo.json") + " --lenient --group 0 --t " +
                                       format_float_shortest(begin) + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["ambient_color"], nlohmann::json::array({255, 255, 255}));
  const test::CliRun nb = test::run_cli("time " + path("nobegin.json") + " --lenient --time 0");
  EXPECT_EQ(nb.code, 0) << nb.err;
}

TEST_F(BadInput, RegionOutputGoesToTheFileNamed) {
  const std::string file = dir_.file("region.json");
  const test::CliRun r = test::run_cli("region builtin -o " + quoted(file));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "");  // the result is the file; the note goes to stderr
  EXPECT_NE(r.err.find("wrote"), std::string::npos) << r.err;
  auto back = load_region(file);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(*back, builtin_region());
}

// Results on stdout, notes on stderr (docs/cli.md "stdout and stderr"): a command whose result
// is a file prints nothing on stdout and notes "wrote FILE" on stderr.
TEST_F(BadInput, AFileResultLeavesStdoutEmpty) {
  const std::string file = dir_.file("curves.png");
  const test::CliRun r = test::run_cli("curves builtin --group 0 -o " + quoted(file));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err.rfind("wrote " + file + " (", 0), 0u) << r.err;
  EXPECT_TRUE(std::filesystem::exists(file));
}

TEST_F(BadInput, VersionPrintsTheVersionAndExits0) {
  const test::CliRun r = test::run_cli("--version");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, std::string("aclight ") + aclight_version() + "\n");
  const test::CliRun v = test::run_cli("version");
  EXPECT_EQ(v.code, 0);
  EXPECT_EQ(v.out, r.out);
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
