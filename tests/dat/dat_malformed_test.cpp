// One test per malformed case of issue 3 / docs/architecture.md "Errors": each asserts its
// ErrorCode and that the message names the file, the record id and the byte offset.
#include <gtest/gtest.h>

#include "aclight/dat.hpp"
#include "support/temp_dir.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

using test::get_u32;
using test::put_u32;

constexpr std::uint32_t kBig = 0x10;     // 3000 bytes: 3 blocks of 1024
constexpr std::uint32_t kZipped = 0x20;  // compressed
constexpr std::uint32_t kSmall = 0x30;

std::vector<std::uint8_t> big_bytes() {
  std::vector<std::uint8_t> b(3000);
  for (std::size_t i = 0; i < b.size(); ++i) b[i] = static_cast<std::uint8_t>(i * 7);
  return b;
}
std::vector<std::uint8_t> zipped_bytes() {
  std::vector<std::uint8_t> b(5000);
  for (std::size_t i = 0; i < b.size(); ++i) b[i] = static_cast<std::uint8_t>((i / 100) & 0xFF);
  return b;
}

std::vector<std::uint8_t> base_file() {
  DatWriter w(DatWriterOptions{.block_size = 1024});
  w.add(kBig, big_bytes());
  w.add(kZipped, zipped_bytes(), true);
  w.add(kSmall, {1, 2, 3, 4});
  return w.build().value();
}

class DatMalformed : public ::testing::Test {
 protected:
  void SetUp() override {
    bytes_ = base_file();
    path_ = dir_.file("bad.dat");
    auto dat = DatFile::open_memory(bytes_);
    ASSERT_TRUE(dat.ok());
    big_ = dat->find(kBig).value();
    zipped_ = dat->find(kZipped).value();
    root_ = static_cast<std::uint32_t>(dat->header().root);
  }
  Result<DatFile> open() {
    test::write_bytes(path_, bytes_);
    return DatFile::open(path_);
  }
  Error read_error(std::uint32_t id) {
    auto dat = open();
    EXPECT_TRUE(dat.ok()) << (dat.ok() ? "" : dat.error().message);
    if (!dat.ok()) return dat.error();
    auto r = dat->read(id);
    EXPECT_FALSE(r.ok());
    return r.ok() ? Error{ErrorCode::kIo, ""} : r.error();
  }
  Error open_error() {
    auto dat = open();
    EXPECT_FALSE(dat.ok());
    return dat.ok() ? Error{ErrorCode::kIo, ""} : dat.error();
  }
  void expect_names(const Error& e, const std::string& id_hex, std::uint64_t offset) {
    EXPECT_NE(e.message.find(path_), std::string::npos) << e.message;
    if (!id_hex.empty()) {
      EXPECT_NE(e.message.find(id_hex), std::string::npos) << e.message;
    }
    EXPECT_NE(e.message.find("byte offset " + std::to_string(offset)), std::string::npos)
        << e.message;
  }

  test::TempDir dir_;
  std::vector<std::uint8_t> bytes_;
  std::string path_;
  DatEntry big_, zipped_;
  std::uint32_t root_ = 0;
};

TEST_F(DatMalformed, BaseFileIsValid) {
  auto dat = open();
  ASSERT_TRUE(dat.ok());
  EXPECT_EQ(dat->read(kBig).value(), big_bytes());
  EXPECT_EQ(dat->read(kZipped).value(), zipped_bytes());
  EXPECT_TRUE(zipped_.compressed());
  EXPECT_LT(zipped_.size, 5000u);
}

TEST_F(DatMalformed, TruncatedHeader) {
  bytes_.resize(0x150);
  Error e = open_error();
  EXPECT_EQ(e.code, ErrorCode::kTruncated);
  expect_names(e, "", 0x150);
  bytes_.clear();
  EXPECT_EQ(open_error().code, ErrorCode::kTruncated);
}

TEST_F(DatMalformed, BadMagic) {
  put_u32(bytes_, 0x140, 0x5443);
  Error e = open_error();
  EXPECT_EQ(e.code, ErrorCode::kBadMagic);
  expect_names(e, "0x00005443", 0x140);
}

TEST_F(DatMalformed, BlockSizeOutOfRange) {
  for (std::uint32_t bs : {0u, 8u, 15u, 65537u, 0x80000000u}) {
    put_u32(bytes_, 0x144, bs);
    Error e = open_error();
    EXPECT_EQ(e.code, ErrorCode::kBadBlockSize) << bs;
    expect_names(e, "", 0x144);
  }
}

TEST_F(DatMalformed, TruncatedFileDisagreesWithHeaderSize) {
  bytes_.resize(bytes_.size() - 100);
  Error e = open_error();
  EXPECT_EQ(e.code, ErrorCode::kBadFileSize);
  expect_names(e, "", 0x148);
}

TEST_F(DatMalformed, RootOffsetOutsideFile) {
  put_u32(bytes_, 0x160, static_cast<std::uint32_t>(bytes_.size()));
  Error e = open_error();
  EXPECT_EQ(e.code, ErrorCode::kOffsetOutOfRange);
  expect_names(e, "", 0x160);
  put_u32(bytes_, 0x160, 0x100);  // inside the header
  EXPECT_EQ(open_error().code, ErrorCode::kOffsetOutOfRange);
}

TEST_F(DatMalformed, BlockLinkOutsideFile) {
  put_u32(bytes_, big_.offset, 0x7FFFFF00u);
  Error e = read_error(kBig);
  EXPECT_EQ(e.code, ErrorCode::kOffsetOutOfRange);
  expect_names(e, "0x00000010", 0x7FFFFF00u);
}

TEST_F(DatMalformed, FreeBlockMarkInChain) {
  std::uint32_t link = get_u32(bytes_, big_.offset);
  put_u32(bytes_, big_.offset, link | 0x80000000u);
  Error e = read_error(kBig);
  EXPECT_EQ(e.code, ErrorCode::kFreeBlockInChain);
  expect_names(e, "0x00000010", big_.offset);
}

TEST_F(DatMalformed, ChainCycle) {
  std::uint32_t second = get_u32(bytes_, big_.offset);
  put_u32(bytes_, second, big_.offset);  // block 2 links back to block 1
  Error e = read_error(kBig);
  EXPECT_EQ(e.code, ErrorCode::kChainCycle);
  expect_names(e, "0x00000010", big_.offset);
}

TEST_F(DatMalformed, ChainShorterThanSize) {
  std::uint32_t second = get_u32(bytes_, big_.offset);
  put_u32(bytes_, second, 0);  // ends after 2 of 3 blocks
  Error e = read_error(kBig);
  EXPECT_EQ(e.code, ErrorCode::kChainTooShort);
  expect_names(e, "0x00000010", second);
}

TEST_F(DatMalformed, RecordSizeLargerThanFile) {
  // Entry 0 of the root leaf (the record 0x10): size field at node byte 252 + 12.
  ASSERT_EQ(get_u32(bytes_, root_ + 4 + 252 + 4), kBig);
  put_u32(bytes_, root_ + 4 + 252 + 12, 0x7FFFFFFFu);
  Error e = read_error(kBig);
  EXPECT_EQ(e.code, ErrorCode::kChainTooShort);
  expect_names(e, "0x00000010", big_.offset);
}

TEST_F(DatMalformed, BadZlibStream) {
  // Stored bytes: u32 size, then the zlib stream; damage the stream's first deflate bytes.
  for (int k = 0; k < 16; ++k) bytes_[zipped_.offset + 4 + 4 + 2 + k] ^= 0xA5;
  Error e = read_error(kZipped);
  EXPECT_EQ(e.code, ErrorCode::kBadZlib);
  expect_names(e, "0x00000020", zipped_.offset);
}

TEST_F(DatMalformed, TruncatedZlibStream) {
  // Claim a shorter stored size: the stream stops before its end.
  std::size_t entry1 = root_ + 4 + 252 + 24;
  ASSERT_EQ(get_u32(bytes_, entry1 + 4), kZipped);
  put_u32(bytes_, entry1 + 12, zipped_.size - 10);
  Error e = read_error(kZipped);
  EXPECT_EQ(e.code, ErrorCode::kBadZlib);
  expect_names(e, "0x00000020", zipped_.offset);
}

TEST_F(DatMalformed, InflatedSizeLargerThanStated) {
  put_u32(bytes_, zipped_.offset + 4, 4999);
  Error e = read_error(kZipped);
  EXPECT_EQ(e.code, ErrorCode::kBadInflatedSize);
  expect_names(e, "0x00000020", zipped_.offset);
}

TEST_F(DatMalformed, InflatedSizeSmallerThanStated) {
  put_u32(bytes_, zipped_.offset + 4, 5001);
  Error e = read_error(kZipped);
  EXPECT_EQ(e.code, ErrorCode::kBadInflatedSize);
  expect_names(e, "0x00000020", zipped_.offset);
}

TEST_F(DatMalformed, ImpossibleInflatedSize) {
  put_u32(bytes_, zipped_.offset + 4, 0xFFFFFFF0u);  // more than zlib's 1032:1 allows
  Error e = read_error(kZipped);
  EXPECT_EQ(e.code, ErrorCode::kBadInflatedSize);
  expect_names(e, "0x00000020", zipped_.offset);
}

TEST_F(DatMalformed, NodeCountTooLarge) {
  put_u32(bytes_, root_ + 4 + 248, 62);
  auto dat = open();
  ASSERT_TRUE(dat.ok());
  auto r = dat->find(kSmall);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kBadCount);
  expect_names(r.error(), "0x00000030", root_);
  EXPECT_EQ(dat->entries().error().code, ErrorCode::kBadCount);
}

TEST_F(DatMalformed, TreeLoop) {
  // The root leaf becomes an internal node whose first branch is itself.
  put_u32(bytes_, root_ + 4, root_);
  auto dat = open();
  ASSERT_TRUE(dat.ok());
  auto r = dat->find(0x01);  // below every entry: descends into Branches[0]
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kTreeLoop);
  expect_names(r.error(), "0x00000001", root_);
  auto all = dat->entries();
  ASSERT_FALSE(all.ok());
  EXPECT_EQ(all.error().code, ErrorCode::kTreeLoop);
  expect_names(all.error(), "directory", root_);
}

// A chain of `levels` internal nodes, each with no entries and Branches[0] pointing at the next,
// the last one a leaf. Nodes are 1716 bytes in two 1024-byte blocks.
std::vector<std::uint8_t> deep_tree(int levels) {
  const std::uint32_t bs = 1024, start = 1024, stride = 2 * bs;
  std::vector<std::uint8_t> b(start + stride * static_cast<std::size_t>(levels), 0);
  put_u32(b, 0x140, kDatMagic);
  put_u32(b, 0x144, bs);
  put_u32(b, 0x148, static_cast<std::uint32_t>(b.size()));
  put_u32(b, 0x160, start);
  for (int k = 0; k < levels; ++k) {
    std::uint32_t at = start + stride * static_cast<std::uint32_t>(k);
    put_u32(b, at, at + bs);                                // link to the node's second block
    put_u32(b, at + 4, k + 1 < levels ? at + stride : 0u);  // Branches[0]
  }
  return b;
}

TEST_F(DatMalformed, TreeTooDeep) {
  bytes_ = deep_tree(kDatMaxTreeDepth + 5);
  auto dat = open();
  ASSERT_TRUE(dat.ok()) << dat.error().message;
  auto r = dat->find(0x1234);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kTreeTooDeep);
  EXPECT_NE(r.error().message.find("0x00001234"), std::string::npos);
  EXPECT_NE(r.error().message.find("byte offset"), std::string::npos);
  auto all = dat->entries();
  ASSERT_FALSE(all.ok());
  EXPECT_EQ(all.error().code, ErrorCode::kTreeTooDeep);
  // One level past the bound fails in both paths too.
  bytes_ = deep_tree(kDatMaxTreeDepth + 1);
  auto over = open();
  ASSERT_TRUE(over.ok());
  EXPECT_EQ(over->find(0x1234).error().code, ErrorCode::kTreeTooDeep);
  EXPECT_EQ(over->entries().error().code, ErrorCode::kTreeTooDeep);
  // At the bound the same shape is fine (and empty).
  bytes_ = deep_tree(kDatMaxTreeDepth);
  auto ok = open();
  ASSERT_TRUE(ok.ok());
  EXPECT_EQ(ok->find(0x1234).error().code, ErrorCode::kNotFound);
  EXPECT_TRUE(ok->entries().ok());
}

TEST_F(DatMalformed, MissingFile) {
  auto dat = DatFile::open(dir_.file("nope.dat"));
  ASSERT_FALSE(dat.ok());
  EXPECT_EQ(dat.error().code, ErrorCode::kIo);
  EXPECT_NE(dat.error().message.find("nope.dat"), std::string::npos);
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
