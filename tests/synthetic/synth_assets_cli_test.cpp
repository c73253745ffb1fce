// `aclight synth assets -o DIR` run as a user would, then `aclight ls` walked over both dats: `show
// --json` on every record (the show contract of docs/assets.md: "type", "id" and the keys of the
// type), `extract --png` on every texture record and `extract -o` on every record, checked against
// what the generator wrote (docs/assets.md "Synthetic assets"). The sanitizer build runs the CLI
// on the first four records of each type and on every 8th record for the extract sweeps
// (tests/support/sanitizer_build.hpp): the same code paths, a fraction of the process starts.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "aclight/asset_type.hpp"
#include "aclight/dat.hpp"
#include "aclight/env_cell.hpp"
#include "aclight/gfxobj.hpp"
#include "aclight/image.hpp"
#include "aclight/landblock_info.hpp"
#include "aclight/record_id.hpp"
#include "aclight/setup.hpp"
#include "aclight/surface.hpp"
#include "aclight/synthetic_assets.hpp"
#include "aclight/texture.hpp"
#include "support/cli_runner.hpp"
#include "support/sanitizer_build.hpp"
#include "support/temp_dir.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

using Json = nlohmann::ordered_json;

class SynthAssetsCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!test::cli_built()) GTEST_SKIP() << "aclight CLI not built";
    const test::CliRun r = test::run_cli("synth assets -o " + dir_.file("out"));
    ASSERT_EQ(r.code, 0) << r.err;
    portal_ = dir_.file("out/client_portal.dat");
    cell_ = dir_.file("out/client_cell_1.dat");
  }

  std::vector<std::uint32_t> ls(const std::string& dat, const std::string& type = "") {
    const test::CliRun r =
        test::run_cli("ls " + dat + " --json" + (type.empty() ? "" : " --type " + type));
    EXPECT_EQ(r.code, 0) << r.err;
    std::vector<std::uint32_t> ids;
    const Json j = Json::parse(r.out);
    for (const auto& rec : j["records"]) ids.push_back(rec["id"].get<std::uint32_t>());
    return ids;
  }
  Json show(const std::string& dat, std::uint32_t id) {
    const test::CliRun r = test::run_cli("show " + dat + " " + format_record_id(id) + " --json");
    EXPECT_EQ(r.code, 0) << format_record_id(id) << ": " << r.err;
    return r.code == 0 ? Json::parse(r.out) : Json{};
  }

  test::TempDir dir_;
  std::string portal_, cell_;
};

TEST_F(SynthAssetsCli, ShowPrintsEveryRecordWithTheContractKeys) {
  for (const std::string& dat : {portal_, cell_}) {
    auto file = DatFile::open(dat);
    ASSERT_TRUE(file.ok());
    const DatKind kind = dat_kind_of_data_set(file->header().data_set);
    const auto ids = ls(dat);
    ASSERT_EQ(ids.size(), file->entries()->size());
    std::map<AssetType, std::size_t> shown;
    for (std::uint32_t id : ids) {
      const AssetType type = asset_type_of(id, kind);
      if (test::kSanitizerBuild && shown[type]++ >= 4) continue;
      const Json j = show(dat, id);
      const auto bytes = *file->read(id);
      ASSERT_EQ(j["type"], asset_type_name(type)) << format_record_id(id);
      EXPECT_EQ(j.begin().key(), "type");
      EXPECT_EQ(j["id"], format_record_id(id));
      // The keys docs/assets.md lists, and their values against the decoded record.
      switch (type) {
        case AssetType::kGfxObj: {
          const GfxObj g = *decode_gfxobj(bytes);
          EXPECT_EQ(j["vertices"].size(), g.vertices.size());
          EXPECT_EQ(j["polygons"].size(), g.polygons.size());
          EXPECT_EQ(j["surfaces"].size(), g.surfaces.size());
          EXPECT_EQ(j["physics_polygons"].size(), g.physics_polygons.size());
          EXPECT_TRUE(j.contains("sort_center"));
          EXPECT_EQ(j["degrade"].is_null(), !g.degrade_id.has_value());
          break;
        }
        case AssetType::kSetup: {
          const aclight::Setup s = *decode_setup(bytes);
          EXPECT_EQ(j["parts"].size(), s.parts.size());
          EXPECT_EQ(j["placement_frames"], s.placement_frames.size());
          EXPECT_EQ(j["lights"].size(), s.lights.size());
          break;
        }
        case AssetType::kPalette:
          EXPECT_EQ(j["colors"].size(), 256u);
          break;
        case AssetType::kSurfaceTexture:
          EXPECT_EQ(j["levels"], Json::array({format_record_id(0x06000000u | (id & 0x00FFFFFF))}));
          break;
        case AssetType::kRenderSurface: {
          const RenderSurface rs = *decode_render_surface(bytes);
          EXPECT_EQ(j["width"], rs.width);
          EXPECT_EQ(j["height"], rs.height);
          EXPECT_EQ(j["format"], pixel_format_name(rs.format));
          EXPECT_EQ(j["data_length"], rs.data.size());
          EXPECT_EQ(j["default_palette"].is_null(), !pixel_format_is_indexed(rs.format));
          break;
        }
        case AssetType::kSurface:
          for (const char* k :
               {"flags", "texture", "palette", "color", "translucency", "luminosity", "diffuse"}) {
            EXPECT_TRUE(j.contains(k)) << k;
          }
          break;
        case AssetType::kEnvironment:
          EXPECT_EQ(j["cell_structs"].size(), 2u);
          break;
        case AssetType::kEnvCell: {
          const EnvCell c = *decode_env_cell(bytes);
          EXPECT_EQ(j["portals"], c.portals.size());
          EXPECT_EQ(j["surfaces"].size(), 4u);
          EXPECT_EQ(j["environment"], format_record_id(kSynthDungeonEnvironment));
          EXPECT_EQ(j["objects"].size(), c.static_objects.size());  // 2 in the corridor
          EXPECT_EQ(j["visible_cells"].size(), 2u);
          break;
        }
        case AssetType::kLandblockInfo: {
          const LandBlockInfo info = *decode_landblock_info(bytes);
          EXPECT_EQ(j["num_cells"], info.num_cells);
          EXPECT_EQ(j["objects"].size(), info.objects.size());
          EXPECT_EQ(j["buildings"].size(), info.buildings.size());
          break;
        }
        case AssetType::kRegion:
        case AssetType::kLandblock:
        case AssetType::kGfxObjDegrade:
          break;
        default:
          ADD_FAILURE() << format_record_id(id) << " has no type";
      }
    }
  }
}

TEST_F(SynthAssetsCli, ShowValuesWorkedOutByHand) {
  // The torch: one point light 1.05 up, colour 0xFFFFB050, falloff 6.
  const Json torch = show(portal_, kSynthTorchSetup);
  ASSERT_EQ(torch["lights"].size(), 1u);
  EXPECT_EQ(torch["lights"][0]["key"], 0);
  EXPECT_EQ(torch["lights"][0]["color"], "0xFFFFB050");
  EXPECT_EQ(torch["lights"][0]["origin"], Json::parse("[0, 0, 1.05]"));
  EXPECT_EQ(torch["lights"][0]["falloff"], 6.0);
  EXPECT_EQ(torch["parts"], Json::array({"0x0100A030"}));
  // The middle cell: corridor (cell struct 1) with two portals.
  const Json corridor = show(cell_, kSynthDungeonCells[1]);
  EXPECT_EQ(corridor["cell_struct"], 1);
  EXPECT_EQ(corridor["portals"], 2);
  EXPECT_EQ(corridor["origin"], Json::parse("[70, 80, 0]"));
  EXPECT_EQ(corridor["objects"][0]["id"], "0x0200A030");
  // Formats by name.
  EXPECT_EQ(show(portal_, synth_render_surface(kSynthTexLeaves))["format"], "DXT1");
  EXPECT_EQ(show(portal_, synth_render_surface(kSynthTexWall))["format"], "CUSTOM_RAW_JPEG");
  const Json roof = show(portal_, synth_render_surface(kSynthTexRoof));
  EXPECT_EQ(roof["format"], "INDEX16");
  EXPECT_EQ(roof["data_length"], 32 * 32 * 2);
  EXPECT_EQ(roof["default_palette"], "0x0400A000");
  const Json solid = show(portal_, kSynthSurfacePortal);
  EXPECT_EQ(solid["color"], "0xFF000000");
  EXPECT_TRUE(solid["texture"].is_null());
  const Json house = show(cell_, kSynthOutdoorLandBlockInfo);
  EXPECT_EQ(house["buildings"][0]["id"], "0x0200A020");
  EXPECT_EQ(house["objects"].size(), 3u);
  EXPECT_EQ(show(portal_, 0x13000000u)["type"], "region");
}

TEST_F(SynthAssetsCli, EveryTextureRecordExtractsToAPng) {
  auto file = DatFile::open(portal_);
  ASSERT_TRUE(file.ok());
  std::size_t count = 0, listed = 0;
  for (const char* type : {"render_surface", "surface_texture", "surface"}) {
    for (std::uint32_t id : ls(portal_, type)) {
      if (listed++ % test::sweep_step(8) != 0) continue;
      const std::string png = dir_.file("t.png");
      const test::CliRun r =
          test::run_cli("extract " + portal_ + " " + format_record_id(id) + " --png " + png);
      ASSERT_EQ(r.code, 0) << format_record_id(id) << ": " << r.err;
      auto img = read_png_rgba(png);
      ASSERT_TRUE(img.ok()) << format_record_id(id);
      const std::uint32_t tex = id & 0x00FFFFFFu;  // 0x0000A0nn, or 0x00F0nnnn (terrain)
      if (id == kSynthSurfaceTorchHandle || id == kSynthSurfacePortal) {
        EXPECT_EQ(img->width, 16);  // a solid colour's swatch, filled to 16 × 16 by extract
        EXPECT_EQ(img->rgba[3], 255);
      } else {
        auto bytes = file->read(synth_render_surface(tex));
        ASSERT_TRUE(bytes.ok()) << format_record_id(id);
        auto rs = decode_render_surface(*bytes);
        ASSERT_TRUE(rs.ok());
        EXPECT_EQ(img->width, static_cast<int>(rs->width)) << format_record_id(id);
        EXPECT_EQ(img->height, static_cast<int>(rs->height)) << format_record_id(id);
      }
      ++count;
    }
  }
  // The 17 asset textures and the 41 terrain images (aclight/synthetic_assets.hpp).
  EXPECT_EQ(listed, 58u + 58u + 19u);
  EXPECT_EQ(count, (listed + test::sweep_step(8) - 1) / test::sweep_step(8));
  // The green moon's P8 texel (0, 0) is index 0: transparent through its clipmap Surface, palette
  // entry 0 with the alpha forced to 255 as a bare RenderSurface.
  const std::string png = dir_.file("moon.png");
  ASSERT_EQ(test::run_cli("extract " + portal_ + " 0x0800A002 --png " + png).code, 0);
  EXPECT_EQ(read_png_rgba(png)->rgba[3], 0);
  ASSERT_EQ(test::run_cli("extract " + portal_ + " 0x0600A002 --png " + png).code, 0);
  EXPECT_EQ(read_png_rgba(png)->rgba[3], 255);
}

TEST_F(SynthAssetsCli, EveryRecordExtractsItsBytes) {
  for (const std::string& dat : {portal_, cell_}) {
    auto file = DatFile::open(dat);
    ASSERT_TRUE(file.ok());
    const auto ids = ls(dat);
    for (std::size_t i = 0; i < ids.size(); i += test::sweep_step(8)) {
      const std::uint32_t id = ids[i];
      const std::string out = dir_.file("rec.bin");
      const test::CliRun r =
          test::run_cli("extract " + dat + " " + format_record_id(id) + " -o " + out);
      ASSERT_EQ(r.code, 0) << r.err;
      EXPECT_EQ(test::read_bytes(out), *file->read(id)) << format_record_id(id);
    }
  }
}

TEST_F(SynthAssetsCli, ContactSheetHoldsEveryTexture) {
  const test::CliRun r =
      test::run_cli("extract " + portal_ + " --contact-sheet " + dir_.file("sheet.png"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("58 textures"), std::string::npos) << r.err;
}

TEST_F(SynthAssetsCli, CompressedOutputReadsTheSameAndBadDirectoriesFail) {
  const test::CliRun z = test::run_cli("synth assets --compress -o " + dir_.file("z"));
  ASSERT_EQ(z.code, 0) << z.err;
  auto plain = DatFile::open(portal_);
  auto packed = DatFile::open(dir_.file("z/client_portal.dat"));
  ASSERT_TRUE(plain.ok() && packed.ok());
  const auto entries = *packed->entries();
  ASSERT_EQ(entries.size(), plain->entries()->size());
  for (const DatEntry& e : entries) {
    EXPECT_TRUE(e.compressed());
    EXPECT_EQ(*packed->read(e), *plain->read(e.id));
  }
  // A directory below a plain file cannot be made: exit 1, the path in the message.
  test::write_bytes(dir_.file("file"), {1, 2, 3});
  const test::CliRun bad = test::run_cli("synth assets -o " + dir_.file("file") + "/sub");
  EXPECT_EQ(bad.code, 1);
  EXPECT_NE(bad.err.find(dir_.file("file") + "/sub"), std::string::npos) << bad.err;
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
