#include <gtest/gtest.h>

#include <thread>

#include "aclight/dat.hpp"
#include "aclight/landblock.hpp"
#include "aclight/synthetic.hpp"
#include "support/temp_dir.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

using test::TempDir;

std::vector<std::uint8_t> pattern(std::uint32_t id, std::size_t n) {
  std::vector<std::uint8_t> b(n);
  std::uint32_t s = id * 2654435761u + 1;
  for (auto& x : b) {
    s = s * 1103515245u + 12345u;
    // Half the records compress well (runs), half barely (noise).
    x = (id & 1) ? static_cast<std::uint8_t>(s >> 24) : static_cast<std::uint8_t>((s >> 28) & 3);
  }
  return b;
}

struct Case {
  int block_size;
  bool compress;
  bool pre_tod;
  int count;
};

std::size_t size_for(int i, int block_size) {
  // Empty, one block, exactly one payload, just over, and many blocks.
  switch (i % 5) {
    case 0:
      return 0;
    case 1:
      return 17;
    case 2:
      return static_cast<std::size_t>(block_size - 4);
    case 3:
      return static_cast<std::size_t>(block_size - 3);
    default:
      return static_cast<std::size_t>(block_size) * 7 + 13;
  }
}

void round_trip(const Case& c) {
  TempDir dir;
  std::string path = dir.file("rt.dat");
  DatWriterOptions o;
  o.block_size = c.block_size;
  o.pre_tod = c.pre_tod;
  o.data_set = 2;
  DatWriter w(o);
  std::vector<std::uint32_t> ids;
  for (int i = 0; i < c.count; ++i) {
    // Ids spread over the whole unsigned range, inserted out of order.
    std::uint32_t id = static_cast<std::uint32_t>(i) * 0x9E3779B1u;
    ids.push_back(id);
    DatWriteRecord r;
    r.id = id;
    r.bytes = pattern(id, size_for(i, c.block_size));
    r.compress = c.compress && (i % 2 == 0);
    r.date = 1000 + i;
    r.iteration = i;
    r.version = 2;
    w.add(std::move(r));
  }
  ASSERT_TRUE(w.write(path).ok());
  auto dat = DatFile::open(path);
  ASSERT_TRUE(dat.ok()) << dat.error().message;
  EXPECT_EQ(dat->header().block_size, c.block_size);
  EXPECT_EQ(dat->header().pre_tod, c.pre_tod);
  EXPECT_EQ(static_cast<std::size_t>(dat->header().file_size), dat->size());
  auto entries = dat->entries();
  ASSERT_TRUE(entries.ok()) << entries.error().message;
  ASSERT_EQ(entries->size(), static_cast<std::size_t>(c.count));
  std::vector<std::uint32_t> sorted = ids;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t k = 0; k < sorted.size(); ++k) EXPECT_EQ((*entries)[k].id, sorted[k]);
  for (int i = 0; i < c.count; ++i) {
    auto e = dat->find(ids[i]);
    ASSERT_TRUE(e.ok()) << e.error().message;
    EXPECT_EQ(e->compressed(), c.compress && (i % 2 == 0));
    if (!c.pre_tod) {
      EXPECT_EQ(e->date, 1000 + i);
      EXPECT_EQ(e->iteration, i);
      EXPECT_EQ(e->version(), 2);
    }
    auto bytes = dat->read(ids[i]);
    ASSERT_TRUE(bytes.ok()) << bytes.error().message;
    EXPECT_EQ(*bytes, pattern(ids[i], size_for(i, c.block_size))) << "record " << i;
  }
  // Absent ids between, below and above the present ones.
  for (std::uint32_t missing : {1u, 0x9E3779B0u, 0xFFFFFFFFu}) {
    auto e = dat->find(missing);
    ASSERT_FALSE(e.ok());
    EXPECT_EQ(e.error().code, ErrorCode::kNotFound);
  }
}

TEST(DatRoundTrip, PortalBlocksUncompressed) {
  round_trip({1024, false, false, 150});
}
TEST(DatRoundTrip, PortalBlocksCompressed) {
  round_trip({1024, true, false, 150});
}
TEST(DatRoundTrip, CellBlocksUncompressed) {
  round_trip({256, false, false, 4000});
}
TEST(DatRoundTrip, CellBlocksCompressed) {
  round_trip({256, true, false, 300});
}
TEST(DatRoundTrip, SingleLeaf) {
  round_trip({1024, true, false, 61});
}
TEST(DatRoundTrip, EmptyDat) {
  round_trip({256, false, false, 0});
}
TEST(DatRoundTrip, PreTodLayout) {
  round_trip({1024, false, true, 200});
}
TEST(DatRoundTrip, OddBlockSize) {
  round_trip({100, true, false, 70});
}

TEST(DatRoundTrip, TreeDepthGrowsAtCapacity) {
  // Capacity of height h is 62^h - 1: 61 entries fit in one leaf, 3843 in two levels.
  for (auto [n, depth] : std::vector<std::pair<int, int>>{{61, 1}, {62, 2}, {3843, 2}, {3844, 3}}) {
    DatWriter w(DatWriterOptions{.block_size = 256});
    for (int i = 0; i < n; ++i)
      w.add(static_cast<std::uint32_t>(i), {static_cast<std::uint8_t>(i)});
    auto bytes = w.build();
    ASSERT_TRUE(bytes.ok());
    auto dat = DatFile::open_memory(std::move(bytes).value());
    ASSERT_TRUE(dat.ok()) << dat.error().message;
    auto stats = dat->tree_stats();
    ASSERT_TRUE(stats.ok()) << stats.error().message;
    EXPECT_EQ(stats->depth, depth) << n;
    EXPECT_EQ(stats->entries, static_cast<std::size_t>(n));
    for (int i = 0; i < n; i += 37) {
      auto r = dat->read(static_cast<std::uint32_t>(i));
      ASSERT_TRUE(r.ok()) << r.error().message;
      EXPECT_EQ((*r)[0], static_cast<std::uint8_t>(i));
    }
  }
}

TEST(DatRoundTrip, LastAddedRecordWins) {
  DatWriter w;
  w.add(5, {1, 2, 3});
  w.add(5, {9});
  auto dat = DatFile::open_memory(w.build().value());
  ASSERT_TRUE(dat.ok());
  EXPECT_EQ(dat->read(5u).value(), std::vector<std::uint8_t>{9});
  EXPECT_EQ(dat->entries()->size(), 1u);
}

TEST(DatRoundTrip, WriteReplacesAtomically) {
  TempDir dir;
  std::string path = dir.file("a.dat");
  test::write_bytes(path, {1, 2, 3});
  DatWriter w;
  w.add(7, {4, 5});
  ASSERT_TRUE(w.write(path).ok());
  EXPECT_TRUE(DatFile::open(path).ok());
  // No temporary file is left behind.
  int files = 0;
  for (auto& e : std::filesystem::directory_iterator(std::filesystem::path(path).parent_path())) {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, 1);
  // A writer failure (unwritable directory) leaves no output at all.
  EXPECT_FALSE(w.write(dir.file("no/such/dir/x.dat")).ok());
}

TEST(DatRoundTrip, ConcurrentReaders) {
  TempDir dir;
  std::string path = dir.file("mt.dat");
  SyntheticWorldOptions o;
  o.blocks_x = 20;
  o.blocks_y = 20;
  o.compress = true;
  ASSERT_TRUE(write_synthetic_world(path, o).ok());
  auto dat = DatFile::open(path);
  ASSERT_TRUE(dat.ok());
  std::vector<int> bad(8, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < 8; ++t) {
    threads.emplace_back([&, t] {
      DatFile copy = *dat;  // copies share the mapping
      for (int k = 0; k < 400; ++k) {
        int x = (k * 7 + t) % 20, y = (k * 13 + 3 * t) % 20;
        auto bytes = (k & 1 ? copy : *dat).read(landblock_id(x, y));
        if (!bytes.ok()) {
          ++bad[t];
          continue;
        }
        auto lb = decode_landblock(*bytes);
        if (!lb.ok() || !(*lb == synthetic_landblock(x, y, o.seed))) ++bad[t];
      }
      if (!copy.entries().ok()) ++bad[t];
    });
  }
  for (auto& th : threads) th.join();
  for (int t = 0; t < 8; ++t) EXPECT_EQ(bad[t], 0) << "thread " << t;
}

TEST(DatRoundTrip, SyntheticWorldSmall) {
  TempDir dir;
  std::string path = dir.file("world.dat");
  SyntheticWorldOptions o;
  o.blocks_x = 12;
  o.blocks_y = 9;
  ASSERT_TRUE(write_synthetic_world(path, o).ok());
  auto dat = DatFile::open(path);
  ASSERT_TRUE(dat.ok());
  EXPECT_EQ(dat->header().block_size, 256);
  EXPECT_EQ(dat->header().data_set, 2u);
  auto entries = dat->entries();
  ASSERT_TRUE(entries.ok());
  ASSERT_EQ(entries->size(), 108u);
  for (const auto& e : *entries) {
    EXPECT_EQ(e.size, kLandblockRecordSize);
    auto lb = decode_landblock(dat->read(e).value());
    ASSERT_TRUE(lb.ok());
    EXPECT_EQ(lb->id, e.id);
  }
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

TEST(DatRoundTrip, WholeSyntheticWorld) {
  // 255 x 255 = 65,025 landblocks: more than 62^2 - 1 = 3843, so the tree has 3 levels.
  test::TempDir dir;
  std::string path = dir.file("client_cell_1.dat");
  ASSERT_TRUE(write_synthetic_world(path).ok());
  auto dat = DatFile::open(path);
  ASSERT_TRUE(dat.ok()) << dat.error().message;
  auto stats = dat->tree_stats();
  ASSERT_TRUE(stats.ok());
  EXPECT_EQ(stats->depth, 3);
  EXPECT_EQ(stats->entries, 65025u);
  auto entries = dat->entries();
  ASSERT_TRUE(entries.ok());
  ASSERT_EQ(entries->size(), 65025u);
  EXPECT_EQ(entries->front().id, 0x0000FFFFu);
  EXPECT_EQ(entries->back().id, 0xFEFEFFFFu);
  std::vector<std::uint8_t> buf;
  int checked = 0;
  for (std::size_t i = 0; i < entries->size(); i += 97) {
    const DatEntry& e = (*entries)[i];
    ASSERT_TRUE(dat->read_into(e, buf).ok());
    auto lb = decode_landblock(buf);
    ASSERT_TRUE(lb.ok());
    EXPECT_EQ(*lb, synthetic_landblock(lb->block_x(), lb->block_y()));
    ++checked;
  }
  EXPECT_GT(checked, 600);
  for (auto [x, y] : std::vector<std::pair<int, int>>{{0, 0}, {254, 254}, {0xA9, 0xB4}, {128, 3}}) {
    auto e = dat->find(landblock_id(x, y));
    ASSERT_TRUE(e.ok()) << e.error().message;
    EXPECT_EQ(e->size, kLandblockRecordSize);
  }
  EXPECT_EQ(dat->find(landblock_id(255, 0)).error().code, ErrorCode::kNotFound);
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
