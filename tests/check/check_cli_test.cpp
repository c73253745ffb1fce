// `aclight check` run as a user would (docs/check.md): exit codes 0 / 1 / 2, the table, the
// --json contract (types [{type, count, decoded, round_trip, failed, bytes, seconds}], failures
// [{id, type, offset, message}]), nothing on stderr through a pipe, --type and --fail-fast.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>

#include "check/check_fixtures.hpp"
#include "support/cli_runner.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

using nlohmann::json;

using test::CliRun;

class CheckCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!test::cli_built()) GTEST_SKIP() << "aclight CLI not built";
    good_ = dir_.file("portal.dat");
    bad_ = dir_.file("portal_bad.dat");
    cell_bad_ = dir_.file("cell_bad.dat");
    test::write_bytes(good_, test::build_dat(DatKind::kPortal, test::good_portal_records()));
    test::write_bytes(bad_, test::corrupt_portal_dat(want_));
    test::write_bytes(cell_bad_, test::corrupt_cell_dat(cell_want_));
  }

  // stdout and stderr are pipes, not terminals; a crash would show as `signalled`.
  CliRun run(const std::string& args) {
    CliRun r = test::run_cli(args);
    EXPECT_FALSE(r.signalled) << args;
    return r;
  }

  test::TempDir dir_;
  std::string good_, bad_, cell_bad_;
  std::vector<test::Expected> want_, cell_want_;
};

// The contract's keys are present with the contract's JSON types.
void expect_contract(const json& j) {
  ASSERT_TRUE(j.contains("types") && j["types"].is_array());
  ASSERT_TRUE(j.contains("failures") && j["failures"].is_array());
  for (const json& t : j["types"]) {
    EXPECT_TRUE(t["type"].is_string());
    for (const char* k : {"count", "decoded", "round_trip", "failed", "bytes"})
      EXPECT_TRUE(t[k].is_number_unsigned()) << k;
    EXPECT_TRUE(t["seconds"].is_number());
  }
  for (const json& f : j["failures"]) {
    EXPECT_TRUE(f["id"].is_string());
    EXPECT_EQ(f["id"].get<std::string>().size(), 10u);  // "0x%08X"
    EXPECT_TRUE(f["type"].is_string());
    EXPECT_TRUE(f["offset"].is_number_unsigned());
    EXPECT_TRUE(f["message"].is_string());
    EXPECT_FALSE(f["message"].get<std::string>().empty());
  }
}

TEST_F(CheckCli, GoodPortalDatExitsZero) {
  CliRun r = run("check " + good_ + " --json");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");  // no progress bar through a pipe
  const json j = json::parse(r.out);
  expect_contract(j);
  EXPECT_TRUE(j["failures"].empty());
  std::set<std::string> types;
  for (const json& t : j["types"]) {
    types.insert(t["type"].get<std::string>());
    EXPECT_EQ(t["decoded"], t["count"]);
    EXPECT_EQ(t["failed"], 0);
  }
  EXPECT_EQ(types, (std::set<std::string>{"gfxobj", "setup", "palette", "surface_texture",
                                          "render_surface", "surface", "environment",
                                          "gfxobj_degrade", "region", "unknown"}));
  EXPECT_EQ(j["records"], test::good_portal_records().size());
  EXPECT_EQ(j["kind"], "portal");

  CliRun table = run("check " + good_);
  EXPECT_EQ(table.code, 0);
  EXPECT_EQ(table.err, "");
  EXPECT_NE(table.out.find("type"), std::string::npos);
  EXPECT_NE(table.out.find("round_trip"), std::string::npos);
  EXPECT_NE(table.out.find("every record decodes"), std::string::npos);
  EXPECT_EQ(table.out.find("failures"), std::string::npos);
}

TEST_F(CheckCli, CorruptPortalDatListsExactlyTheInjectedFailures) {
  CliRun r = run("check " + bad_ + " --json --jobs 2");
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_EQ(r.err, "");
  const json j = json::parse(r.out);
  expect_contract(j);
  ASSERT_EQ(j["failures"].size(), want_.size());
  for (std::size_t i = 0; i < want_.size(); ++i) {
    const json& f = j["failures"][i];
    EXPECT_EQ(f["id"], format_record_id(want_[i].id));
    EXPECT_EQ(f["type"], asset_type_name(want_[i].type));
    EXPECT_EQ(f["offset"], want_[i].offset);
    EXPECT_EQ(f["stage"], dat_check_stage_name(want_[i].stage));
    EXPECT_EQ(f["code"], error_code_name(want_[i].code));
  }
  // The table is still printed, then the failures.
  CliRun table = run("check " + bad_);
  EXPECT_EQ(table.code, 1);
  EXPECT_NE(table.out.find("gfxobj"), std::string::npos);
  EXPECT_NE(table.out.find("failures (" + std::to_string(want_.size()) + "):"), std::string::npos);
  for (const auto& e : want_) EXPECT_NE(table.out.find(format_record_id(e.id)), std::string::npos);
}

TEST_F(CheckCli, CorruptCellDat) {
  CliRun r = run("check " + cell_bad_ + " --json");
  EXPECT_EQ(r.code, 1);
  const json j = json::parse(r.out);
  expect_contract(j);
  ASSERT_EQ(j["failures"].size(), cell_want_.size());
  for (std::size_t i = 0; i < cell_want_.size(); ++i) {
    EXPECT_EQ(j["failures"][i]["id"], format_record_id(cell_want_[i].id));
    EXPECT_EQ(j["failures"][i]["offset"], cell_want_[i].offset);
  }
}

TEST_F(CheckCli, SynthWorld) {
  const std::string world = dir_.file("world.dat");
  ASSERT_EQ(run("synth world --blocks 4 -o " + world).code, 0);
  CliRun r = run("check " + world + " --json");
  EXPECT_EQ(r.code, 0);
  const json j = json::parse(r.out);
  expect_contract(j);
  ASSERT_EQ(j["types"].size(), 1u);
  EXPECT_EQ(j["types"][0]["type"], "landblock");
  EXPECT_EQ(j["types"][0]["count"], 16);
  EXPECT_EQ(j["types"][0]["round_trip"], 16);
  EXPECT_EQ(j["types"][0]["bytes"], 16 * 252);
}

TEST_F(CheckCli, TypeAndFailFast) {
  CliRun r = run("check " + bad_ + " --json --type setup");
  EXPECT_EQ(r.code, 1);
  json j = json::parse(r.out);
  ASSERT_EQ(j["types"].size(), 1u);
  EXPECT_EQ(j["types"][0]["type"], "setup");
  EXPECT_EQ(j["types"][0]["count"], 2);
  ASSERT_EQ(j["failures"].size(), 1u);
  EXPECT_EQ(j["failures"][0]["id"], "0x02000002");

  r = run("check " + bad_ + " --json --type environment");
  EXPECT_EQ(r.code, 0);

  r = run("check " + bad_ + " --json --fail-fast --jobs 1");
  EXPECT_EQ(r.code, 1);
  j = json::parse(r.out);
  ASSERT_EQ(j["failures"].size(), 1u);
  EXPECT_EQ(j["failures"][0]["id"], "0x01000002");
  EXPECT_EQ(j["stopped_early"], true);
}

TEST_F(CheckCli, ProgressBarOnlyOnATerminal) {
  const CliRun tty = test::run_cli_on_terminal("check " + good_);
  if (tty.code == test::kNoTerminal) GTEST_SKIP() << "no pseudo-terminals";
  EXPECT_EQ(tty.code, 0);
  EXPECT_NE(tty.out.find("check ["), std::string::npos) << tty.out;
  EXPECT_NE(tty.out.find("records/s  ETA"), std::string::npos);
  EXPECT_NE(tty.out.find("\r\x1b[K"), std::string::npos);  // redrawn in place, erased at the end
  EXPECT_NE(tty.out.find("every record decodes"), std::string::npos);
  // Through a pipe: no bar (the other tests check that stderr stays empty).
  const CliRun piped = run("check " + good_);
  EXPECT_EQ(piped.err, "");
  EXPECT_EQ(piped.out.find("check ["), std::string::npos);
}

TEST_F(CheckCli, HighresSuppliesRenderSurfaces) {
  auto records = test::good_portal_records();
  records.push_back({0x05000003, test::surface_texture(0x05000003, {0x06000010})});
  records.push_back({0x08000010, test::textured_surface(0x05000003)});
  const std::string portal = dir_.file("portal_needs_highres.dat");
  const std::string highres = dir_.file("highres.dat");
  test::write_bytes(portal, test::build_dat(DatKind::kPortal, records));
  test::write_bytes(
      highres, test::build_dat(DatKind::kPortal,
                               {{0x06000010, encode_render_surface(test::test_render_surface(
                                                 0x06000010, PixelFormat::kR5G6B5, 2, 2, 8))}}));
  CliRun without = run("check " + portal + " --json");
  EXPECT_EQ(without.code, 0);  // a missing reference is not a failure
  json j = json::parse(without.out);
  ASSERT_EQ(j["missing"].size(), 1u);
  EXPECT_EQ(j["missing"][0]["id"], "0x08000010");
  EXPECT_EQ(j["missing"][0]["reference"], "0x06000010");
  EXPECT_EQ(j["missing"][0]["offset"], 4);
  CliRun table = run("check " + portal);
  EXPECT_NE(table.out.find("--highres"), std::string::npos);  // the CLI says how to resolve it
  CliRun with = run("check " + portal + " --json --highres " + highres);
  EXPECT_EQ(with.code, 0);
  EXPECT_TRUE(json::parse(with.out)["missing"].empty());
  EXPECT_EQ(run("check " + portal + " --highres " + dir_.file("absent.dat")).code, 1);
}

TEST_F(CheckCli, UsageErrorsExitTwo) {
  EXPECT_EQ(run("check").code, 2);
  EXPECT_EQ(run("check " + good_ + " --type nonsense").code, 2);
  EXPECT_EQ(run("check " + good_ + " --jobs 0").code, 2);
  EXPECT_EQ(run("check " + good_ + " --jobs many").code, 2);
  EXPECT_EQ(run("check " + good_ + " --bogus").code, 2);
  // A file that is not there is not a usage error.
  CliRun missing = run("check " + dir_.file("absent.dat"));
  EXPECT_EQ(missing.code, 1);
  EXPECT_NE(missing.err.find("absent.dat"), std::string::npos);
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
