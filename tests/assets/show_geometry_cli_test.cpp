// `aclight show DAT ID [--json]` for the geometry and terrain records and `aclight ls --type`,
// run as a user would on dats written with DatWriter (docs/assets.md "aclight show"). The
// expected values are the worked examples' numbers.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "aclight/dat.hpp"
#include "aclight/landblock.hpp"
#include "aclight/load_region.hpp"
#include "aclight/region.hpp"
#include "assets/worked_examples.hpp"
#include "support/cli_runner.hpp"
#include "support/temp_dir.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

using nlohmann::json;

class ShowCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!test::cli_built()) GTEST_SKIP() << "aclight CLI not built";
    DatWriter portal;
    portal.add(0x01000001, test::gfxobj_worked_example());
    portal.add(0x02000001, test::setup_worked_example(), true);
    portal.add(0x0D000001, test::environment_worked_example());
    // GfxObjDegradeInfo 0x11000001: one level, 0x01000001, mode 1, distances 0, 10, 25.
    portal.add(0x11000001, test::hex("01 00 00 11 01 00 00 00 01 00 00 01 01 00 00 00 "
                                     "00 00 00 00 00 00 20 41 00 00 C8 41"));
    portal.add(kRegionRecordId, encode_region(builtin_region()));
    portal.add(0x03000001, {1, 2, 3, 4});                    // an animation: no decoder
    portal.add(0x01000002, test::hex("02 00 00 01 02 00"));  // a truncated GfxObj
    ASSERT_TRUE(portal.write(portal_).ok());

    DatWriterOptions cell_options;
    cell_options.data_set = 2;
    cell_options.block_size = 256;
    DatWriter cell(cell_options);
    cell.add(0xA9B40100, test::env_cell_worked_example());
    cell.add(0xA9B4FFFE, test::landblock_info_worked_example());
    Landblock block;
    block.id = 0xA9B4FFFF;
    block.has_objects = 1;
    for (int i = 0; i < kLandblockVertices; ++i) {
      block.terrain[i] = static_cast<std::uint16_t>(i * 4);
      block.height[i] = static_cast<std::uint8_t>(i);
    }
    cell.add(0xA9B4FFFF, encode_landblock(block));
    ASSERT_TRUE(cell.write(cell_).ok());
  }

  json show_json(const std::string& dat, const std::string& id) {
    test::CliRun r = test::run_cli("show " + dat + " " + id + " --json");
    EXPECT_EQ(r.code, 0) << r.err;
    if (r.code != 0) return json::object();
    return json::parse(r.out);
  }

  test::TempDir dir_;
  std::string portal_ = dir_.file("portal.dat");
  std::string cell_ = dir_.file("cell.dat");
};

TEST_F(ShowCli, GfxObj) {
  const json j = show_json(portal_, "0x01000001");
  EXPECT_EQ(j["type"], "gfxobj");
  EXPECT_EQ(j["id"], "0x01000001");
  EXPECT_EQ(j["flags"], 2);
  EXPECT_EQ(j["surfaces"], json::array({"0x08000001"}));
  ASSERT_EQ(j["vertices"].size(), 3u);
  EXPECT_EQ(j["vertices"][1]["position"], json::array({1.0, 0.0, 0.0}));
  EXPECT_EQ(j["vertices"][1]["normal"], json::array({0.0, 0.0, 1.0}));
  EXPECT_EQ(j["vertices"][2]["uvs"], json::parse("[[0.0, 1.0]]"));
  ASSERT_EQ(j["polygons"].size(), 1u);
  const json& p = j["polygons"][0];
  EXPECT_EQ(p["vertices"], json::array({0, 1, 2}));
  EXPECT_EQ(p["stippling"], 0);
  EXPECT_EQ(p["sides_type"], 0);
  EXPECT_EQ(p["pos_surface"], 0);
  EXPECT_EQ(p["neg_surface"], -1);
  EXPECT_EQ(p["pos_uvs"], json::array({0, 0, 0}));
  EXPECT_TRUE(p["neg_uvs"].is_null());
  EXPECT_EQ(j["physics_polygons"], json::array());
  EXPECT_EQ(j["sort_center"], json::array({0.25, 0.25, 0.0}));
  EXPECT_TRUE(j["degrade"].is_null());

  test::CliRun text = test::run_cli("show " + portal_ + " 0x01000001");
  EXPECT_EQ(text.code, 0) << text.err;
  EXPECT_NE(text.out.find("1 drawing"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("triangles   1"), std::string::npos) << text.out;
}

TEST_F(ShowCli, SetupLightsAndPlacements) {
  const json j = show_json(portal_, "0x02000001");
  EXPECT_EQ(j["type"], "setup");
  EXPECT_EQ(j["flags"], 0);
  EXPECT_EQ(j["parts"], json::array({"0x01000001"}));
  EXPECT_EQ(j["placement_frames"], 1);
  ASSERT_EQ(j["lights"].size(), 1u);
  const json& l = j["lights"][0];
  EXPECT_EQ(l["key"], 0);
  EXPECT_EQ(l["origin"], json::array({0.0, 0.0, 1.0}));
  EXPECT_EQ(l["orientation"], json::array({1.0, 0.0, 0.0, 0.0}));
  EXPECT_EQ(l["color"], "0xFFFAC800");
  EXPECT_EQ(l["intensity"], 100.0);
  EXPECT_EQ(l["falloff"], 5.0);
  EXPECT_EQ(l["cone_angle"], 0.0);
}

TEST_F(ShowCli, EnvironmentAndDegrade) {
  const json j = show_json(portal_, "0x0D000001");
  EXPECT_EQ(j["type"], "environment");
  ASSERT_EQ(j["cell_structs"].size(), 1u);
  EXPECT_EQ(j["cell_structs"][0]["index"], 0);
  EXPECT_EQ(j["cell_structs"][0]["vertices"], 6);
  EXPECT_EQ(j["cell_structs"][0]["polygons"], 2);
  EXPECT_EQ(j["cell_structs"][0]["portals"], 1);

  const json d = show_json(portal_, "0x11000001");
  EXPECT_EQ(d["type"], "gfxobj_degrade");
  ASSERT_EQ(d["degrades"].size(), 1u);
  EXPECT_EQ(d["degrades"][0]["gfxobj"], "0x01000001");
  EXPECT_EQ(d["degrades"][0]["max_dist"], 25.0);
}

TEST_F(ShowCli, EnvCell) {
  const json j = show_json(cell_, "0xA9B40100");
  EXPECT_EQ(j["type"], "env_cell");
  EXPECT_EQ(j["id"], "0xA9B40100");
  EXPECT_EQ(j["flags"], 2);
  EXPECT_EQ(j["surfaces"], json::array({"0x08000032"}));
  EXPECT_EQ(j["environment"], "0x0D000001");
  EXPECT_EQ(j["cell_struct"], 0);
  EXPECT_EQ(j["origin"], json::array({10.0, 20.0, 0.0}));
  EXPECT_EQ(j["orientation"], json::array({1.0, 0.0, 0.0, 0.0}));
  EXPECT_EQ(j["portals"], 0);
  EXPECT_EQ(j["visible_cells"], json::array());
  ASSERT_EQ(j["objects"].size(), 1u);
  EXPECT_EQ(j["objects"][0]["id"], "0x02000001");
  EXPECT_EQ(j["objects"][0]["origin"], json::array({12.0, 22.0, 0.5}));
  EXPECT_EQ(j["objects"][0]["orientation"], json::array({1.0, 0.0, 0.0, 0.0}));
}

TEST_F(ShowCli, LandBlockInfo) {
  const json j = show_json(cell_, "0xA9B4FFFE");
  EXPECT_EQ(j["type"], "landblock_info");
  EXPECT_EQ(j["num_cells"], 1);
  ASSERT_EQ(j["objects"].size(), 1u);
  EXPECT_EQ(j["objects"][0]["id"], "0x01000001");
  EXPECT_EQ(j["objects"][0]["origin"], json::array({96.0, 96.0, 40.0}));
  ASSERT_EQ(j["buildings"].size(), 1u);
  EXPECT_EQ(j["buildings"][0]["id"], "0x01000002");
  EXPECT_EQ(j["buildings"][0]["origin"], json::array({100.0, 100.0, 40.0}));
  EXPECT_EQ(j["buildings"][0]["orientation"], json::array({1.0, 0.0, 0.0, 0.0}));
  EXPECT_EQ(j["buildings"][0]["portals"], 1);
}

TEST_F(ShowCli, RegionAndLandblock) {
  const json r = show_json(portal_, "0x13000000");
  EXPECT_EQ(r["type"], "region");
  EXPECT_EQ(r["id"], "0x13000000");
  EXPECT_EQ(r["name"], builtin_region().name);
  EXPECT_TRUE(r.contains("sky"));

  const json b = show_json(cell_, "0xA9B4FFFF");
  EXPECT_EQ(b["type"], "landblock");
  ASSERT_EQ(b["terrain"].size(), 81u);
  ASSERT_EQ(b["height"].size(), 81u);
  EXPECT_EQ(b["terrain"][80], 320);
  EXPECT_EQ(b["height"][80], 80);
  test::CliRun text = test::run_cli("show " + cell_ + " 0xA9B4FFFF");
  EXPECT_EQ(text.code, 0) << text.err;
  // Row y = 8 starts with vertex (0, 8): index 8, terrain 0x0020, height 8.
  EXPECT_NE(text.out.find("0020/  8"), std::string::npos) << text.out;
}

TEST_F(ShowCli, Errors) {
  test::CliRun r = test::run_cli("show " + portal_ + " 0x01000002 --json");
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(r.out.empty());
  EXPECT_NE(r.err.find("gfxobj record 0x01000002"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("byte offset"), std::string::npos) << r.err;
  r = test::run_cli("show " + portal_ + " 0x03000001");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("no type"), std::string::npos) << r.err;
  r = test::run_cli("show " + portal_ + " 0x0D000099");
  EXPECT_EQ(r.code, 1);
  r = test::run_cli("show " + portal_ + " notanid");
  EXPECT_EQ(r.code, 2);
}

TEST_F(ShowCli, LsByType) {
  test::CliRun r = test::run_cli("ls " + portal_ + " --type gfxobj --json");
  ASSERT_EQ(r.code, 0) << r.err;
  json j = json::parse(r.out);
  ASSERT_EQ(j["records"].size(), 2u);
  EXPECT_EQ(j["records"][0]["id"], 0x01000001);
  EXPECT_EQ(j["records"][1]["id"], 0x01000002);
  r = test::run_cli("ls " + cell_ + " --type env_cell --json");
  ASSERT_EQ(r.code, 0) << r.err;
  j = json::parse(r.out);
  ASSERT_EQ(j["records"].size(), 1u);
  EXPECT_EQ(j["records"][0]["id"], 0xA9B40100u);
  // In the cell dat, 0xA9B4FFFF is a landblock even though the same number would be no GfxObj.
  r = test::run_cli("ls " + cell_ + " --type landblock");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("0xA9B4FFFF"), std::string::npos);
  EXPECT_EQ(r.out.find("0xA9B4FFFE"), std::string::npos);
  r = test::run_cli("ls " + portal_ + " --type setup");
  EXPECT_NE(r.out.find("0x02000001"), std::string::npos);
  EXPECT_EQ(r.out.find("0x01000001"), std::string::npos);
  r = test::run_cli("ls " + portal_ + " --type texture");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("not a record type"), std::string::npos);
  r = test::run_cli("ls " + portal_ + " --type \"\"");
  EXPECT_EQ(r.code, 2);
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
