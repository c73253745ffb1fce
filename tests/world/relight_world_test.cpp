// relight_world and its output file, on real cell dats written to a temporary directory.
#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "aclight/dat.hpp"
#include "aclight/landblock.hpp"
#include "aclight/load_region.hpp"
#include "aclight/synthetic.hpp"
#include "aclight/terrain.hpp"
#include "aclight/world.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

namespace fs = std::filesystem;

class RelightWorldTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("aclight_world_test_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::create_directories(dir_);
    auto r = load_region("builtin");
    ASSERT_TRUE(r.ok()) << r.error().message;
    region_ = *r;
    Moment noon;
    noon.t = 0.5f;
    noon.group = 0;
    auto s = snapshot_at(region_, noon);
    ASSERT_TRUE(s.ok()) << s.error().message;
    noon_ = *s;
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  Landblock flat(int x, int y) const {
    Landblock lb;
    lb.id = landblock_id(x, y);
    lb.height.fill(7);
    return lb;
  }

  fs::path dir_;
  Region region_;
  AtmosphereSnapshot noon_;
};

std::vector<std::uint8_t> read_file(const std::string& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

std::uint32_t u32_at(const std::vector<std::uint8_t>& b, std::size_t off) {
  return b[off] | (b[off + 1] << 8) | (b[off + 2] << 16) | (std::uint32_t{b[off + 3]} << 24);
}

TEST_F(RelightWorldTest, FlatDatGivesTheNoonColourEverywhereAndTheDocumentedFile) {
  // Three level blocks (normals exactly (0,0,1)) and a LandBlockInfo record (0xXXYYFFFE), which
  // must be skipped. Noon of the builtin Sunny group (docs/sky.md "The builtin region", bracket
  // 0.27→0.61): by CLandBlockStruct::calc_lighting (docs/lighting.md "retail-terrain") with S_z =
  // 0.708457053 (python3, see tests/capi/capi_test.c): r = min(1, …) = 1, g = 0.913012862, b =
  // 0.76951772 → bytes truncated (ACRender::landPolyDraw) (255, 232, 196).
  DatWriter writer(DatWriterOptions{256, 2});
  writer.add(landblock_id(2, 1), encode_landblock(flat(2, 1)));
  writer.add(landblock_id(0, 5), encode_landblock(flat(0, 5)));
  writer.add(landblock_id(0, 5) - 1, std::vector<std::uint8_t>(40, 0));  // 0x0005FFFE
  writer.add(landblock_id(1, 0), encode_landblock(flat(1, 0)));
  ASSERT_TRUE(writer.write(path("cell.dat")).ok());

  WorldSource src;
  src.cell_dat = path("cell.dat");
  RelightWorldOptions opt;
  opt.threads = 2;
  std::vector<std::string> stages_seen;
  opt.progress = [&](std::string_view s, std::size_t done, std::size_t total) {
    if (done == total) stages_seen.emplace_back(s);
  };
  auto world = relight_world(src, region_, noon_, opt);
  ASSERT_TRUE(world.ok()) << world.error().message;
  ASSERT_EQ(world->block_ids.size(), 3u);
  EXPECT_EQ(world->block_ids[0], 0x0005FFFFu);
  EXPECT_EQ(world->block_ids[1], 0x0100FFFFu);
  EXPECT_EQ(world->block_ids[2], 0x0201FFFFu);
  ASSERT_EQ(world->colors.size(), 3u * 81);
  for (const Rgba8& c : world->colors) EXPECT_EQ(c, (Rgba8{255, 232, 196, 255}));
  ASSERT_EQ(world->stages.size(), 4u);
  EXPECT_EQ(world->stages[0].name, "read");
  EXPECT_EQ(world->stages[3].name, "relight");
  EXPECT_EQ(stages_seen, (std::vector<std::string>{"read", "decode", "geometry", "relight"}));

  // docs/relight-world.md "Output file": 32-byte header, then per block u32 id + 81 RGBA8.
  auto written = write_world_lighting(path("lighting.bin"), *world);
  ASSERT_TRUE(written.ok()) << written.error().message;
  const auto b = read_file(path("lighting.bin"));
  ASSERT_EQ(b.size(), 32u + 3 * (4 + 81 * 4));
  EXPECT_EQ(*written, b.size());
  EXPECT_EQ(std::memcmp(b.data(), "ACLW", 4), 0);
  EXPECT_EQ(u32_at(b, 4), 1u);            // version
  EXPECT_EQ(u32_at(b, 8), 3u);            // blocks
  EXPECT_EQ(u32_at(b, 12), 81u);          // vertices per block
  EXPECT_EQ(u32_at(b, 16), 1u);           // RGBA8
  EXPECT_EQ(u32_at(b, 20), 0x3F000000u);  // t = 0.5f
  EXPECT_EQ(u32_at(b, 24), 0u);           // day group
  EXPECT_EQ(u32_at(b, 28), 0u);           // retail-terrain
  EXPECT_EQ(u32_at(b, 32), 0x0005FFFFu);
  EXPECT_EQ(u32_at(b, 32 + 328), 0x0100FFFFu);
  EXPECT_EQ(b[36 + 0], 255);
  EXPECT_EQ(b[36 + 1], 232);
  EXPECT_EQ(b[36 + 2], 196);
  EXPECT_EQ(b[36 + 3], 255);
  EXPECT_FALSE(fs::exists(path("lighting.bin.tmp")));
}

TEST_F(RelightWorldTest, SyntheticWorldMatchesPerBlockGeometryAndThreadCountsAgree) {
  WorldSource src;
  src.synthetic = true;
  src.blocks_x = 3;
  src.blocks_y = 2;
  RelightWorldOptions one;
  one.threads = 1;
  auto a = relight_world(src, region_, noon_, one);
  ASSERT_TRUE(a.ok()) << a.error().message;
  RelightWorldOptions many;
  many.threads = 3;
  many.extra_relight_passes = 3;  // the same colours again, each pass timed
  auto b = relight_world(src, region_, noon_, many);
  ASSERT_TRUE(b.ok());
  EXPECT_EQ(a->relight_passes.size(), 1u);
  ASSERT_EQ(b->relight_passes.size(), 4u);
  EXPECT_EQ(b->stages.back().seconds, b->relight_passes.front());
  EXPECT_EQ(a->block_ids, b->block_ids);
  EXPECT_EQ(a->colors, b->colors);
  EXPECT_EQ(a->stages[0].name, "generate");
  ASSERT_EQ(a->block_ids.size(), 6u);
  const std::uint32_t expect_ids[6] = {0x0000FFFF, 0x0001FFFF, 0x0100FFFF,
                                       0x0101FFFF, 0x0200FFFF, 0x0201FFFF};
  const FrameLighting frame = make_frame_lighting(
      noon_.lighting(), LightingModel::preset(LightingModelKind::kRetailTerrain));
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(a->block_ids[i], expect_ids[i]);
    // The pipeline is the composition of the public steps: the block's own normals, lit.
    const Landblock lb = synthetic_landblock(static_cast<int>(expect_ids[i] >> 24),
                                             static_cast<int>((expect_ids[i] >> 16) & 0xFF));
    const TerrainBlock tb =
        build_terrain_block(lb, std::span<const float, 256>{region_.land_defs.land_height_table});
    for (int v = 0; v < 81; ++v) {
      EXPECT_EQ(a->colors[i * 81 + v], to_rgba8(light_vertex(frame, tb.vertex_normals[v])))
          << "block " << i << " vertex " << v;
    }
  }
  // The synthetic hills are not flat: some vertex is darker than the level-ground colour.
  bool darker = false;
  for (const Rgba8& c : a->colors) darker |= c.g < 232;
  EXPECT_TRUE(darker);
}

TEST_F(RelightWorldTest, LodRetailLightsEachBlockFromItsRingsGeometry) {
  // A 7 × 7 synthetic world, viewer in block (3, 3): offsets −3..3, so rings 1, 2 and 4 appear.
  WorldSource src;
  src.synthetic = true;
  src.blocks_x = src.blocks_y = 7;
  RelightWorldOptions opt;
  opt.threads = 2;
  opt.lod_retail = true;
  opt.viewer_block_x = 3;
  opt.viewer_block_y = 3;
  auto w = relight_world(src, region_, noon_, opt);
  ASSERT_TRUE(w.ok()) << w.error().message;
  ASSERT_EQ(w->block_ids.size(), 49u);
  ASSERT_EQ(w->first_vertex.size(), 50u);
  const FrameLighting frame = make_frame_lighting(
      noon_.lighting(), LightingModel::preset(LightingModelKind::kRetailTerrain));
  const std::span<const float, 256> table{region_.land_defs.land_height_table};
  std::size_t expect_total = 0;
  for (std::size_t i = 0; i < 49; ++i) {
    const int bx = static_cast<int>(w->block_ids[i] >> 24);
    const int by = static_cast<int>((w->block_ids[i] >> 16) & 0xFF);
    const int d = std::max(std::abs(bx - 3), std::abs(by - 3));
    const int want = d <= 1 ? 1 : d == 2 ? 2 : 4;
    ASSERT_EQ(w->poly_sizes[i], want) << bx << "," << by;
    const BlockOrient o = block_orient(bx - 3, by - 3);
    const TerrainBlock tb =
        build_terrain_block(synthetic_landblock(bx, by), table, o.poly_size, o.trans_dir);
    ASSERT_EQ(w->first_vertex[i + 1] - w->first_vertex[i], tb.vertex_normals.size());
    for (std::size_t v = 0; v < tb.vertex_normals.size(); ++v) {
      EXPECT_EQ(w->colors[w->first_vertex[i] + v],
                to_rgba8(light_vertex(frame, tb.vertex_normals[v])))
          << bx << "," << by << " vertex " << v;
    }
    const int svc = 8 / want + 1;
    expect_total += static_cast<std::size_t>(svc * svc);
  }
  // 9 × 81 + 16 × 25 + 24 × 9.
  EXPECT_EQ(expect_total, 9u * 81 + 16 * 25 + 24 * 9);
  EXPECT_EQ(w->colors.size(), expect_total);
  // The file: version 2, variable vertex count (0), the viewer block after the header.
  auto written = write_world_lighting(path("lod.bin"), *w);
  ASSERT_TRUE(written.ok()) << written.error().message;
  const auto b = read_file(path("lod.bin"));
  ASSERT_EQ(b.size(), 36u + 49 * 8 + expect_total * 4);
  EXPECT_EQ(u32_at(b, 4), 2u);
  EXPECT_EQ(u32_at(b, 12), 0u);
  EXPECT_EQ(u32_at(b, 32), 0x0303u);
  EXPECT_EQ(u32_at(b, 36), 0x0000FFFFu);  // block (0, 0), d = 3: poly size 4
  EXPECT_EQ(u32_at(b, 40), 4u);
  EXPECT_EQ(u32_at(b, 36 + 8 + 9 * 4), 0x0001FFFFu);
}

TEST_F(RelightWorldTest, BadRecordIsAnErrorNamingTheBlock) {
  DatWriter writer(DatWriterOptions{256, 2});
  writer.add(landblock_id(1, 2), std::vector<std::uint8_t>(100, 0));  // 252 bytes expected
  ASSERT_TRUE(writer.write(path("bad.dat")).ok());
  WorldSource src;
  src.cell_dat = path("bad.dat");
  auto world = relight_world(src, region_, noon_);
  ASSERT_FALSE(world.ok());
  EXPECT_NE(world.error().message.find("0x0102FFFF"), std::string::npos) << world.error().message;

  WorldSource missing;
  missing.cell_dat = path("missing.dat");
  EXPECT_FALSE(relight_world(missing, region_, noon_).ok());

  WorldSource too_big;
  too_big.synthetic = true;
  too_big.blocks_x = 256;
  EXPECT_FALSE(relight_world(too_big, region_, noon_).ok());
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
