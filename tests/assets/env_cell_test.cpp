// EnvCell records (docs/assets.md "EnvCell"): the worked example byte for byte in both
// directions, the end-of-retail vectors rebuilt with their layouts checked by hand, flags,
// portals and malformed records.
#include "aclight/env_cell.hpp"

#include <gtest/gtest.h>

#include "assets/spec_bytes.hpp"
#include "assets/worked_examples.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

using test::hex;
using namespace test;

EnvCell worked_example_struct() {
  EnvCell c;
  c.id = c.cell_id = 0xA9B40100;
  c.flags = kEnvCellHasStaticObjects;
  c.surfaces = {0x32};
  c.environment_id = 1;
  c.position.origin = {10, 20, 0};
  c.static_objects = {StaticObject{0x02000001, Frame{{12, 22, 0.5f}, {}}}};
  return c;
}

TEST(EnvCell, WorkedExampleBothDirections) {
  const auto bytes = env_cell_worked_example();
  ASSERT_EQ(bytes.size(), 86u);
  auto c = decode_env_cell(bytes);
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_EQ(*c, worked_example_struct());
  EXPECT_EQ(c->surface_did(0), 0x08000032u);
  EXPECT_EQ(c->environment_did(), 0x0D000001u);
  EXPECT_EQ(encode_env_cell(worked_example_struct()), bytes);
}

// EoR 0x00020102 (DatReaderWriter EnvCellTests): surfaces {0x10C, 0x10D, 0x10E, 0x34, 0x10F,
// 0x10C}, environment 0x2E6, cellstruct 2, origin (0, -40, -12), quaternion (-0.707107, 0, 0,
// -0.707107); portals (0x2, 3, 0x104, 3), (0x3, 4, 0x101, 1), (0x1, 5, 0x103, 2); 20 visible
// cells (their numbers are not quoted: 0x100..0x113 here). Flags are not quoted: 0.
TEST(EnvCell, EndOfRetail00020102) {
  EnvCell c;
  c.id = c.cell_id = 0x00020102;
  c.surfaces = {0x10C, 0x10D, 0x10E, 0x34, 0x10F, 0x10C};
  c.environment_id = 0x2E6;
  c.cell_struct = 2;
  c.position = Frame{{0, -40, -12}, {-0.707107f, 0, 0, -0.707107f}};
  c.portals = {{0x2, 3, 0x104, 3}, {0x3, 4, 0x101, 1}, {0x1, 5, 0x103, 2}};
  for (std::uint16_t i = 0; i < 20; ++i) c.visible_cells.push_back(0x100 + i);
  const auto bytes = encode_env_cell(c);
  // By hand: 12 + 4 counts, 6 surfaces to 28, environment and cellstruct to 32, frame to 60,
  // 3 portals to 84, 20 visible cells to 124.
  ASSERT_EQ(bytes.size(), 124u);
  EXPECT_EQ(std::vector<std::uint8_t>(bytes.begin() + 12, bytes.begin() + 16), hex("06 03 14 00"));
  EXPECT_EQ(std::vector<std::uint8_t>(bytes.begin() + 22, bytes.begin() + 24), hex("34 00"));
  EXPECT_EQ(std::vector<std::uint8_t>(bytes.begin() + 28, bytes.begin() + 32), hex("E6 02 02 00"));
  // -40 = 0xC2200000, -12 = 0xC1400000.
  EXPECT_EQ(std::vector<std::uint8_t>(bytes.begin() + 36, bytes.begin() + 44),
            hex("00 00 20 C2 00 00 40 C1"));
  EXPECT_EQ(std::vector<std::uint8_t>(bytes.begin() + 60, bytes.begin() + 68),
            hex("02 00 03 00 04 01 03 00"));
  auto back = decode_env_cell(bytes);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(*back, c);
  // Duplicates in the surface list are kept.
  EXPECT_EQ(back->surface_did(5), 0x0800010Cu);
  EXPECT_FALSE(back->portals[0].portal_side());  // flag 0x2: portal_side false
  EXPECT_FALSE(back->portals[0].exact_match());
  EXPECT_TRUE(back->portals[1].exact_match());
  EXPECT_TRUE(back->portals[2].portal_side());
  EXPECT_EQ(back->cell_did(back->portals[0].other_cell_id), 0x00020104u);
  EXPECT_EQ(back->static_objects.size(), 0u);
}

// EoR 0x7D64010D: SeenOutside | HasStaticObjects, 16 surfaces (first 0x0372, last 0x071B),
// environment 0x03B2, cellstruct 13, origin (85.5, 109.5, 12), quaternion (0.707107, 0, 0,
// -0.707107); 2 portals, 13 visible cells, 4 static objects, the first 0x0200033F at
// (77, 118, 12). Unquoted values are made up.
TEST(EnvCell, EndOfRetail7D64010D) {
  EnvCell c;
  c.id = c.cell_id = 0x7D64010D;
  c.flags = kEnvCellSeenOutside | kEnvCellHasStaticObjects;
  for (std::uint16_t i = 0; i < 16; ++i) c.surfaces.push_back(0x0372 + i);
  c.surfaces.back() = 0x071B;
  c.environment_id = 0x03B2;
  c.cell_struct = 13;
  c.position = Frame{{85.5f, 109.5f, 12}, {0.707107f, 0, 0, -0.707107f}};
  c.portals = {{0, 1, 0x10C, 0}, {kPortalOtherOutside, 2, 0xFFFF, 0}};
  for (std::uint16_t i = 0; i < 13; ++i) c.visible_cells.push_back(0x100 + i);
  c.static_objects = {{0x0200033F, Frame{{77, 118, 12}, {}}},
                      {0x02000340, Frame{}},
                      {0x02000341, Frame{}},
                      {0x01000042, Frame{}}};
  const auto bytes = encode_env_cell(c);
  // By hand: 16 + 32 surfaces + 4 + 28 frame = 80, portals to 96, 13 visible cells to 122: the
  // static-object count sits at 122, 2 past a multiple of 4, with no pad before it.
  ASSERT_EQ(bytes.size(), 122u + 4 + 4 * 32);
  EXPECT_EQ(std::vector<std::uint8_t>(bytes.begin() + 122, bytes.begin() + 130),
            hex("04 00 00 00 3F 03 00 02"));
  // 77 = 0x429A0000, 118 = 0x42EC0000, 12 = 0x41400000.
  EXPECT_EQ(std::vector<std::uint8_t>(bytes.begin() + 130, bytes.begin() + 142),
            hex("00 00 9A 42 00 00 EC 42 00 00 40 41"));
  auto back = decode_env_cell(bytes);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(*back, c);
  EXPECT_TRUE(back->seen_outside());
  EXPECT_TRUE(back->portals[1].other_is_outside());
  EXPECT_EQ(back->surface_did(0), 0x08000372u);
  EXPECT_EQ(back->surface_did(15), 0x0800071Bu);
}

TEST(EnvCell, FlagsFollowContent) {
  EnvCell c = worked_example_struct();
  c.flags = kEnvCellSeenOutside;  // static objects present: 0x2 is set on writing
  c.restriction_obj = 0x7F000001;
  auto bytes = encode_env_cell(c);
  EXPECT_EQ(bytes[4],
            kEnvCellSeenOutside | kEnvCellHasStaticObjects | kEnvCellHasRestrictionObject);
  ASSERT_EQ(bytes.size(), 90u);
  EXPECT_EQ(std::vector<std::uint8_t>(bytes.end() - 4, bytes.end()), hex("01 00 00 7F"));
  auto back = decode_env_cell(bytes);
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->restriction_obj, 0x7F000001u);
  // Flag 0x2 with an empty list (not written by retail, accepted) reads and writes back as is.
  auto empty = env_cell_worked_example();
  empty.resize(0x32);
  test::append(empty, hex("00 00 00 00"));
  auto e = decode_env_cell(empty);
  ASSERT_TRUE(e.ok()) << e.error().message;
  EXPECT_TRUE(e->static_objects.empty());
  EXPECT_EQ(encode_env_cell(*e), empty);
}

TEST(EnvCell, MalformedRecords) {
  const auto good = env_cell_worked_example();
  for (std::size_t n = 4; n < good.size(); ++n) {
    auto c = decode_env_cell(std::span(good).first(n));
    ASSERT_FALSE(c.ok()) << n;
    EXPECT_NE(c.error().message.find("env_cell record 0xA9B40100"), std::string::npos);
    EXPECT_NE(c.error().message.find("byte offset"), std::string::npos);
  }
  auto b = good;
  b[0x0D] = 0xFF;  // 255 portals: 2040 bytes
  auto c = decode_env_cell(b);
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.error().code, ErrorCode::kBadCount);
  EXPECT_NE(c.error().message.find("byte offset 12"), std::string::npos);
  b = good;
  test::put(b, 0x32, hex("00 00 00 01"));  // 16 million static objects
  c = decode_env_cell(b);
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.error().code, ErrorCode::kBadCount);
  EXPECT_NE(c.error().message.find("byte offset 50"), std::string::npos);
  b = good;
  b.push_back(0);
  c = decode_env_cell(b);
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.error().message.find("byte offset 86"), std::string::npos);
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
