// LandBlockInfo records (docs/assets.md "LandBlockInfo"): the worked example byte for byte in
// both directions, the end-of-retail vectors rebuilt, the building-portal pad and malformed
// records.
#include "aclight/landblock_info.hpp"

#include <gtest/gtest.h>

#include "assets/spec_bytes.hpp"
#include "assets/worked_examples.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

using test::hex;
using namespace test;

LandBlockInfo worked_example_struct() {
  LandBlockInfo info;
  info.id = 0xA9B4FFFE;
  info.num_cells = 1;
  info.objects = {StaticObject{0x01000001, Frame{{96, 96, 40}, {}}}};
  info.pack_mask = kLandBlockInfoHasRestrictions;
  BuildInfo b;
  b.model_id = 0x01000002;
  b.frame.origin = {100, 100, 40};
  b.portals = {BuildingPortal{0x1, 0x0100, 0, {0x0100}}};
  info.buildings = {b};
  info.restriction_bucket_count = 8;
  info.restrictions = {RestrictionEntry{0xA9B40100, 0x7F000001}};
  return info;
}

TEST(LandBlockInfo, WorkedExampleBothDirections) {
  const auto bytes = landblock_info_worked_example();
  ASSERT_EQ(bytes.size(), 112u);
  auto info = decode_landblock_info(bytes);
  ASSERT_TRUE(info.ok()) << info.error().message;
  EXPECT_EQ(*info, worked_example_struct());
  EXPECT_EQ(encode_landblock_info(worked_example_struct()), bytes);
}

// EoR 0x1455FFFE: num_cells 5; 1 building 0x010011A9, num_leaves 127, origin (174.003, 17.634,
// 70), quaternion (0.392739, 0, 0, -0.91965); 1 portal: flags 0x3, other cell 0x104, other
// portal 1, stabs 256-260; no restriction table.
TEST(LandBlockInfo, EndOfRetail1455FFFE) {
  LandBlockInfo info;
  info.id = 0x1455FFFE;
  info.num_cells = 5;
  BuildInfo b;
  b.model_id = 0x010011A9;
  b.frame = Frame{{174.003f, 17.634f, 70}, {0.392739f, 0, 0, -0.91965f}};
  b.num_leaves = 127;
  b.portals = {BuildingPortal{0x3, 0x104, 1, {256, 257, 258, 259, 260}}};
  info.buildings = {b};
  const auto bytes = encode_landblock_info(info);
  // By hand: 12 + 4 (count 1, mask 0) + building 40 + portal 8 + 5 stabs 10 + 2 pad = 76.
  ASSERT_EQ(bytes.size(), 76u);
  EXPECT_EQ(std::vector<std::uint8_t>(bytes.begin() + 12, bytes.begin() + 16), hex("01 00 00 00"));
  EXPECT_EQ(std::vector<std::uint8_t>(bytes.begin() + 48, bytes.begin() + 52), hex("7F 00 00 00"));
  EXPECT_EQ(std::vector<std::uint8_t>(bytes.begin() + 56, bytes.begin() + 64),
            hex("03 00 04 01 01 00 05 00"));
  EXPECT_EQ(std::vector<std::uint8_t>(bytes.begin() + 72, bytes.end()), hex("04 01 00 00"));
  auto back = decode_landblock_info(bytes);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(*back, info);
  EXPECT_TRUE(back->restrictions.empty());
}

// EoR 0x5262FFFE: num_cells 74, no objects, no buildings, one restriction whose value is
// 0x7526200C (its key is open; 0x5262010C here), pack_mask 1, bucket count 8 as DatReaderWriter
// writes.
TEST(LandBlockInfo, EndOfRetail5262FFFE) {
  LandBlockInfo info;
  info.id = 0x5262FFFE;
  info.num_cells = 74;
  info.restrictions = {{0x5262010C, 0x7526200C}};
  const auto bytes = encode_landblock_info(info);
  EXPECT_EQ(bytes, hex("FE FF 62 52 4A 00 00 00 00 00 00 00 00 00 01 00 01 00 08 00 "
                       "0C 01 62 52 0C 20 26 75"));
  auto back = decode_landblock_info(bytes);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->pack_mask, 1);
  EXPECT_EQ(*back, [&] {
    LandBlockInfo e = info;
    e.pack_mask = 1;
    return e;
  }());
}

TEST(LandBlockInfo, PackMaskBitsAndEmptyTable) {
  // pack_mask 2 has no table bit (retail tests bit 0x1): nothing follows the buildings.
  const auto bytes = hex("FE FF 00 01 00 00 00 00 00 00 00 00 00 00 02 00");
  auto info = decode_landblock_info(bytes);
  ASSERT_TRUE(info.ok()) << info.error().message;
  EXPECT_EQ(info->pack_mask, 2);
  EXPECT_EQ(encode_landblock_info(*info), bytes);
  // The bit with an empty table, 16 buckets: kept.
  const auto table = hex("FE FF 00 01 00 00 00 00 00 00 00 00 00 00 01 00 00 00 10 00");
  info = decode_landblock_info(table);
  ASSERT_TRUE(info.ok()) << info.error().message;
  EXPECT_EQ(info->restriction_bucket_count, 16);
  EXPECT_EQ(encode_landblock_info(*info), table);
}

TEST(LandBlockInfo, MalformedRecords) {
  const auto good = landblock_info_worked_example();
  for (std::size_t n = 4; n < good.size(); ++n) {
    auto info = decode_landblock_info(std::span(good).first(n));
    ASSERT_FALSE(info.ok()) << n;
    EXPECT_NE(info.error().message.find("landblock_info record 0xA9B4FFFE"), std::string::npos);
    EXPECT_NE(info.error().message.find("byte offset"), std::string::npos);
  }
  auto b = good;
  b[0x62] = 1;  // a non-zero pad byte after the odd stab list
  auto info = decode_landblock_info(b);
  ASSERT_FALSE(info.ok());
  EXPECT_EQ(info.error().code, ErrorCode::kBadValue);
  EXPECT_NE(info.error().message.find("byte offset 98"), std::string::npos);
  b = good;
  test::put(b, 0x2C, hex("FF FF"));  // 65535 buildings
  info = decode_landblock_info(b);
  ASSERT_FALSE(info.ok());
  EXPECT_EQ(info.error().code, ErrorCode::kBadCount);
  EXPECT_NE(info.error().message.find("byte offset 44"), std::string::npos);
  b = good;
  test::put(b, 0x64, hex("FF 00"));  // 255 restrictions
  info = decode_landblock_info(b);
  ASSERT_FALSE(info.ok());
  EXPECT_EQ(info.error().code, ErrorCode::kBadCount);
  EXPECT_NE(info.error().message.find("byte offset 100"), std::string::npos);
  b = good;
  b.push_back(0);
  info = decode_landblock_info(b);
  ASSERT_FALSE(info.ok());
  EXPECT_NE(info.error().message.find("byte offset 112"), std::string::npos);
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
