// Dats built byte by byte from the tables of docs/dat.md "Reading a dat: `DatFile`", independently
// of DatWriter.
#include <gtest/gtest.h>

#include "aclight/dat.hpp"
#include "support/temp_dir.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

using test::put_u32;

constexpr std::uint32_t kBs = 1024;

struct Handmade {
  std::vector<std::uint8_t> b = std::vector<std::uint8_t>(1024, 0);
  std::uint32_t next = 1024;
  bool pre_tod = false;
  std::uint32_t alloc(std::uint32_t blocks) {
    std::uint32_t at = next;
    next += blocks * kBs;
    b.resize(next, 0);
    return at;
  }
  // A record in one block: link 0, payload.
  std::uint32_t record(const std::vector<std::uint8_t>& payload) {
    std::uint32_t at = alloc(1);
    std::copy(payload.begin(), payload.end(), b.begin() + at + 4);
    return at;
  }
  struct E {
    std::uint32_t id, offset, size;
  };
  // A node in two chained blocks (one when it fits). `branches` fills from slot 0; other slots get
  // `filler`.
  std::uint32_t node(const std::vector<std::uint32_t>& branches, const std::vector<E>& entries,
                     std::uint32_t filler) {
    std::vector<std::uint8_t> n(pre_tod ? 62 * 4 + 4 + 61 * 12 : 1716, 0);
    for (int i = 0; i < 62; ++i) {
      put_u32(n, 4 * i, i < static_cast<int>(branches.size()) ? branches[i] : filler);
    }
    put_u32(n, 248, static_cast<std::uint32_t>(entries.size()));
    for (std::size_t e = 0; e < entries.size(); ++e) {
      if (pre_tod) {
        std::size_t at = 252 + 12 * e;
        put_u32(n, at, entries[e].id);
        put_u32(n, at + 4, entries[e].offset);
        put_u32(n, at + 8, entries[e].size);
      } else {
        std::size_t at = 252 + 24 * e;
        put_u32(n, at, 0x00020000u);  // version 2, not compressed
        put_u32(n, at + 4, entries[e].id);
        put_u32(n, at + 8, entries[e].offset);
        put_u32(n, at + 12, entries[e].size);
        put_u32(n, at + 16, 1234567890u);
        put_u32(n, at + 20, 42);
      }
    }
    if (n.size() <= kBs - 4) {  // a pre-ToD node (984 bytes) fits one block
      std::uint32_t at = alloc(1);
      std::copy(n.begin(), n.end(), b.begin() + at + 4);
      return at;
    }
    std::uint32_t at = alloc(2);
    put_u32(b, at, at + kBs);
    std::copy(n.begin(), n.begin() + (kBs - 4), b.begin() + at + 4);
    std::copy(n.begin() + (kBs - 4), n.end(), b.begin() + at + kBs + 4);
    return at;
  }
  void header(std::uint32_t root) {
    if (pre_tod) {
      put_u32(b, 0x12C, kDatMagic);
      put_u32(b, 0x130, kBs);
      put_u32(b, 0x134, static_cast<std::uint32_t>(b.size()));
      put_u32(b, 0x138, 77);  // iteration
      put_u32(b, 0x148, root);
    } else {
      put_u32(b, 0x140, kDatMagic);
      put_u32(b, 0x144, kBs);
      put_u32(b, 0x148, static_cast<std::uint32_t>(b.size()));
      put_u32(b, 0x14C, 1);
      put_u32(b, 0x160, root);
      put_u32(b, 0x174, 110);
      put_u32(b, 0x18C, 6657);
    }
  }
};

std::vector<std::uint8_t> payload_of(std::uint32_t id) {
  return {static_cast<std::uint8_t>(id), static_cast<std::uint8_t>(id >> 8),
          static_cast<std::uint8_t>(id >> 16), static_cast<std::uint8_t>(id >> 24), 0xAB};
}

Handmade two_level(bool pre_tod) {
  Handmade h;
  h.pre_tod = pre_tod;
  std::vector<std::uint32_t> ids = {0x00000005u, 0x7FFFFFFFu, 0x80000000u, 0x80000001u,
                                    0xFFFFFFF0u};
  std::vector<Handmade::E> e;
  for (auto id : ids) e.push_back({id, h.record(payload_of(id)), 5});
  // Left leaf filled with 0, right leaf with DRW's 0xCDCDCDCD; the root uses 2 branches and
  // its stale slots hold garbage that must never be followed (BTree::Search, docs/dat.md "B-tree").
  std::uint32_t left = h.node({}, {e[0], e[1]}, 0);
  std::uint32_t right = h.node({}, {e[3], e[4]}, kDatNoChild);
  std::uint32_t root = h.node({left, right, right, 0x12345678u}, {e[2]}, 0x0BADF00Du);
  h.header(root);
  return h;
}

void check_two_level(const DatFile& dat) {
  for (std::uint32_t id : {0x00000005u, 0x7FFFFFFFu, 0x80000000u, 0x80000001u, 0xFFFFFFF0u}) {
    auto r = dat.read(id);
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_EQ(*r, payload_of(id));
  }
  for (std::uint32_t id : {0u, 6u, 0x80000002u, 0xFFFFFFFFu}) {
    auto r = dat.find(id);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, ErrorCode::kNotFound);
    EXPECT_NE(r.error().message.find("not found"), std::string::npos);
  }
  auto all = dat.entries();
  ASSERT_TRUE(all.ok()) << all.error().message;
  ASSERT_EQ(all->size(), 5u);
  EXPECT_EQ((*all)[2].id, 0x80000000u);
  auto stats = dat.tree_stats();
  ASSERT_TRUE(stats.ok());
  EXPECT_EQ(stats->depth, 2);
  EXPECT_EQ(stats->nodes, 3u);
}

TEST(DatHandmade, TwoLevelTreeUnsignedIdsStaleSlots) {
  test::TempDir dir;
  Handmade h = two_level(false);
  std::string path = dir.file("hand.dat");
  test::write_bytes(path, h.b);
  auto dat = DatFile::open(path);
  ASSERT_TRUE(dat.ok()) << dat.error().message;
  EXPECT_FALSE(dat->header().pre_tod);
  EXPECT_EQ(dat->header().engine_version, 110u);
  EXPECT_EQ(dat->header().minor_version, 6657u);
  check_two_level(*dat);
  auto e = dat->find(0x80000001u).value();
  EXPECT_EQ(e.version(), 2);
  EXPECT_FALSE(e.compressed());
  EXPECT_EQ(e.date, 1234567890);
  EXPECT_EQ(e.iteration, 42);
}

TEST(DatHandmade, PreTodLayout) {
  test::TempDir dir;
  Handmade h = two_level(true);
  std::string path = dir.file("portal.dat");
  test::write_bytes(path, h.b);
  auto dat = DatFile::open(path);
  ASSERT_TRUE(dat.ok()) << dat.error().message;
  EXPECT_TRUE(dat->header().pre_tod);
  EXPECT_EQ(dat->header().iteration, 77u);
  check_two_level(*dat);
}

TEST(DatHandmade, HeaderFileSizeSmallerThanRealSizeIsAccepted) {
  // Trailing bytes after the header's file size are ignored (docs/dat.md).
  Handmade h = two_level(false);
  h.b.resize(h.b.size() + 4096, 0xEE);
  auto dat = DatFile::open_memory(h.b);
  ASSERT_TRUE(dat.ok()) << dat.error().message;
  check_two_level(*dat);
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
