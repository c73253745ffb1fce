// `aclight relight-world` as a user runs it: the real program, JSON on stdout, the -o file.
#include <gtest/gtest.h>
#include <pty.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "support/cli_runner.hpp"

namespace ACLIGHT_TEST_LOCAL {

namespace fs = std::filesystem;

TEST(RelightWorldCliTest, ProgressBarOnATerminalOnly) {
  // On a terminal each stage draws a bar redrawn in place (carriage return + erase line) with
  // count, rate and ETA, ending on the full count; issue 6, docs/relight-world.md "Progress".
  const aclight::test::CliRun tty = aclight::test::run_cli_on_terminal(
      "relight-world --synthetic builtin --t 0.5 --size 12 --threads 2 "
      "--probe-mib 4 --repeats 0");
  if (tty.code == aclight::test::kNoTerminal)
    GTEST_SKIP() << "forkpty: no pseudo-terminal on this system";
  ASSERT_EQ(tty.code, 0) << tty.out;
  EXPECT_NE(tty.out.find("\r\x1b[K"), std::string::npos) << tty.out;
  for (const char* stage : {"generate", "decode", "geometry", "relight"}) {
    EXPECT_NE(tty.out.find(std::string("\x1b[K") + stage), std::string::npos) << stage;
  }
  EXPECT_NE(tty.out.find("144/144 blocks"), std::string::npos) << tty.out;
  EXPECT_NE(tty.out.find("blocks/s"), std::string::npos);
  EXPECT_NE(tty.out.find("ETA"), std::string::npos);
  // With --json, even on a terminal, only the JSON object is written.
  const aclight::test::CliRun json = aclight::test::run_cli_on_terminal(
      "relight-world --synthetic builtin --t 0.5 --size 12 --probe-mib 4 --repeats 0 --json");
  ASSERT_EQ(json.code, 0) << json.out;
  EXPECT_EQ(json.out.find("\x1b[K"), std::string::npos) << json.out;
  EXPECT_EQ(nlohmann::json::parse(json.out)["blocks"], 144);
  // Not a terminal (a pipe): no bar either.
  const aclight::test::CliRun piped = aclight::test::run_cli(
      "relight-world --synthetic builtin --t 0.5 --size 12 --probe-mib 4 2>&1");
  ASSERT_EQ(piped.code, 0);
  EXPECT_EQ(piped.out.find("\x1b[K"), std::string::npos) << piped.out;
  EXPECT_NE(piped.out.find("relight tick"), std::string::npos) << piped.out;
}

TEST(RelightWorldCliTest, SyntheticJsonAndOutputFile) {
  const fs::path dir = fs::temp_directory_path() / "aclight_relight_world_cli_test";
  fs::create_directories(dir);
  const std::string out = (dir / "lighting.bin").string();
  // With --json nothing but the object may appear: stdout is the object, stderr is empty (no
  // progress).
  aclight::test::CliRun r = aclight::test::run_cli(
      "relight-world --synthetic builtin --t 0.5 --size 4 --threads 2 --probe-mib 4 --repeats 3 "
      "--json -o " +
      out);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["blocks"], 16);
  EXPECT_EQ(j["vertices"], 16 * 81);
  EXPECT_EQ(j["threads"], 2);
  EXPECT_EQ(j["model"], "retail-terrain");
  EXPECT_GT(j["bandwidth_bytes_per_second"].get<double>(), 0.0);
  std::vector<std::string> names;
  for (const auto& s : j["stages"]) {
    names.push_back(s["name"]);
    EXPECT_GE(s["seconds"].get<double>(), 0.0);
    EXPECT_GT(s["bytes"].get<double>(), 0.0);
  }
  EXPECT_EQ(names,
            (std::vector<std::string>{"generate", "decode", "geometry", "relight", "write"}));
  EXPECT_GT(j["total"]["ratio_to_bound"].get<double>(), 0.0);
  // The first relight pass and 3 more; the tick is the median of those 3, with the relight
  // stage's bytes: 16·81 vertices × (12 + 4).
  ASSERT_EQ(j["relight_passes"].size(), 4u);
  EXPECT_EQ(j["stages"][3]["seconds"], j["relight_passes"][0]);
  EXPECT_EQ(j["relight_tick"]["repeats"], 3);
  EXPECT_EQ(j["relight_tick"]["bytes"], 16 * 81 * 16);
  std::vector<double> ticks{j["relight_passes"][1], j["relight_passes"][2], j["relight_passes"][3]};
  std::sort(ticks.begin(), ticks.end());
  EXPECT_EQ(j["relight_tick"]["median_seconds"].get<double>(), ticks[1]);
  EXPECT_EQ(aclight::test::run_cli("relight-world --synthetic builtin --t 0.5 --repeats 1001").code,
            2);
  // docs/relight-world.md: 32 + blocks × 328 bytes.
  EXPECT_EQ(j["output_bytes"], 32 + 16 * 328);
  EXPECT_EQ(fs::file_size(out), 32u + 16 * 328);

  EXPECT_EQ(aclight::test::run_cli("relight-world builtin --t 0.5").code,
            2);  // no CELL.dat and no --synthetic
  EXPECT_EQ(
      aclight::test::run_cli("relight-world " + (dir / "missing.dat").string() + " builtin --t 0.5")
          .code,
      1);
  EXPECT_NE(aclight::test::run_cli("relight-world --synthetic builtin").code, 0);  // no moment

  // --lod retail around block 0x0202 of a 12 × 12 world (blocks 0..11): d ≤ 1 covers x, y in
  // 1..3, 9 blocks of 81 vertices; d = 2 the rest of 0..4, 25 − 9 = 16 of 25; d = 3..4 the rest of
  // 0..6, 49 − 25 = 24 of 9; the other 144 − 49 = 95 are poly 8, 4 vertices each:
  // 729 + 400 + 216 + 380 = 1725 vertices.
  r = aclight::test::run_cli(
      "relight-world --synthetic builtin --t 0.5 --size 12 --probe-mib 4 --repeats 0 --lod "
      "retail --viewer 0x0202 --json -o " +
      out);
  ASSERT_EQ(r.code, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["lod"], "retail");
  EXPECT_EQ(j["viewer_block"], "0x0202");
  EXPECT_EQ(j["vertices"], 1725);
  // Version 2: 36-byte header, per block id + poly size + colours.
  EXPECT_EQ(fs::file_size(out), 36u + 144 * 8 + 1725 * 4);
  EXPECT_EQ(aclight::test::run_cli("relight-world --synthetic builtin --t 0.5 --lod retail").code,
            2);  // no viewer
  EXPECT_EQ(
      aclight::test::run_cli("relight-world --synthetic builtin --t 0.5 --viewer 0x0101").code, 2);
  EXPECT_EQ(aclight::test::run_cli("relight-world --synthetic builtin --t 0.5 --lod half").code, 2);
  fs::remove_all(dir);
}

}  // namespace ACLIGHT_TEST_LOCAL
