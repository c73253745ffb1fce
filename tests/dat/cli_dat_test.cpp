// The dat subcommands of the aclight CLI, run as a user would (docs/dat.md "Command line").
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "aclight/dat.hpp"
#include "aclight/json.hpp"
#include "aclight/synthetic.hpp"
#include "support/cli_runner.hpp"
#include "support/temp_dir.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

class CliDat : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!test::cli_built()) GTEST_SKIP() << "aclight CLI not built";
  }
  test::TempDir dir_;
};

TEST_F(CliDat, PackLsInfoExtract) {
  std::vector<std::uint8_t> a(5000), b = {1, 2, 3};
  for (std::size_t i = 0; i < a.size(); ++i) a[i] = static_cast<std::uint8_t>(i % 251);
  test::write_bytes(dir_.file("a.bin"), a);
  test::write_bytes(dir_.file("b.bin"), b);
  std::string dat = dir_.file("p.dat");
  test::CliRun p = test::run_cli("pack -o " + dat + " --compress --block-size 256 0x13000000:" +
                                 dir_.file("a.bin") + " 42:" + dir_.file("b.bin"));
  ASSERT_EQ(p.code, 0) << p.err;

  test::CliRun ls = test::run_cli("ls " + dat + " --json");
  ASSERT_EQ(ls.code, 0) << ls.err;
  auto j = nlohmann::json::parse(ls.out);
  ASSERT_EQ(j["records"].size(), 2u);
  EXPECT_EQ(j["records"][0]["id"], 42);
  EXPECT_EQ(j["records"][1]["id"], 318767104);
  EXPECT_EQ(j["records"][1]["compressed"], true);
  EXPECT_TRUE(j["records"][1]["size"].is_number());

  test::CliRun info = test::run_cli("info " + dat + " --json");
  ASSERT_EQ(info.code, 0) << info.err;
  auto ji = nlohmann::json::parse(info.out);
  EXPECT_EQ(ji["block_size"], 256);
  EXPECT_EQ(ji["records"], 2);
  EXPECT_EQ(ji["tree_depth"], 1);
  test::CliRun info_text = test::run_cli("info " + dat);
  EXPECT_EQ(info_text.code, 0);
  EXPECT_NE(info_text.out.find("depth 1"), std::string::npos) << info_text.out;

  test::CliRun ex = test::run_cli("extract " + dat + " 0x13000000 -o " + dir_.file("out.bin"));
  ASSERT_EQ(ex.code, 0) << ex.err;
  EXPECT_EQ(test::read_bytes(dir_.file("out.bin")), a);
  test::CliRun ex2 = test::run_cli("extract " + dat + " 42 -o " + dir_.file("out2.bin"));
  ASSERT_EQ(ex2.code, 0) << ex2.err;
  EXPECT_EQ(test::read_bytes(dir_.file("out2.bin")), b);
}

TEST_F(CliDat, ErrorsExitOneOrTwoNeverASignal) {
  test::write_bytes(dir_.file("junk.dat"), std::vector<std::uint8_t>(1000, 0x5A));
  DatWriter w;
  w.add(1, {1});
  ASSERT_TRUE(w.write(dir_.file("ok.dat")).ok());
  struct Case {
    std::string args;
    int code;
  };
  for (const Case& c : std::vector<Case>{
           {"info " + dir_.file("junk.dat"), 1},
           {"info " + dir_.file("missing.dat"), 1},
           {"ls " + dir_.file("junk.dat") + " --json", 1},
           {"extract " + dir_.file("ok.dat") + " 0xNOPE -o " + dir_.file("x"), 2},
           {"extract " + dir_.file("ok.dat") + " 7 -o " + dir_.file("x"), 1},
           {"pack -o " + dir_.file("y.dat") + " nocolon", 2},
           {"pack -o " + dir_.file("y.dat") + " 5:" + dir_.file("missing.bin"), 1},
           {"pack -o " + dir_.file("y.dat") + " --block-size 4 5:" + dir_.file("junk.dat"), 2},
           {"region " + dir_.file("junk.dat"), 1},
           {"region builtin --encode", 2},
           {"info", 2},
       }) {
    test::CliRun r = test::run_cli(c.args);
    EXPECT_FALSE(r.signalled) << c.args;
    EXPECT_EQ(r.code, c.code) << c.args << "\n" << r.err;
    EXPECT_TRUE(r.out.empty() || c.code == 2) << c.args;
    EXPECT_FALSE(r.err.empty()) << c.args;
  }
  EXPECT_FALSE(std::filesystem::exists(dir_.file("y.dat")));
}

TEST_F(CliDat, RegionJsonEncodeAndDat) {
  Region region = synthetic_region(5, 11);
  std::string json_path = dir_.file("r.json");
  std::string text = region_to_json(region);
  test::write_bytes(json_path, std::vector<std::uint8_t>(text.begin(), text.end()));
  // JSON -> binary record
  test::CliRun enc = test::run_cli("region " + json_path + " --encode -o " + dir_.file("r.bin"));
  ASSERT_EQ(enc.code, 0) << enc.err;
  EXPECT_EQ(test::read_bytes(dir_.file("r.bin")), encode_region(region));
  // binary record in a portal dat -> JSON, exactly the original text
  DatWriter w;
  w.add(kRegionRecordId, encode_region(region), true);
  ASSERT_TRUE(w.write(dir_.file("client_portal.dat")).ok());
  test::CliRun js = test::run_cli("region " + dir_.file("client_portal.dat") + " --json");
  ASSERT_EQ(js.code, 0) << js.err;
  EXPECT_EQ(js.out, text + "\n");
  // raw record -> JSON
  test::CliRun raw = test::run_cli("region " + dir_.file("r.bin") + " --json");
  ASSERT_EQ(raw.code, 0) << raw.err;
  EXPECT_EQ(raw.out, text + "\n");
  // builtin summary
  test::CliRun b = test::run_cli("region builtin");
  ASSERT_EQ(b.code, 0) << b.err;
  EXPECT_NE(b.out.find("day groups"), std::string::npos);
  test::CliRun bj = test::run_cli("region builtin --json");
  ASSERT_EQ(bj.code, 0);
  EXPECT_TRUE(region_from_json(bj.out).ok());
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
