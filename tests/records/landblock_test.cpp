#include "aclight/landblock.hpp"

#include <gtest/gtest.h>

#include "aclight/synthetic.hpp"
#include "records/le_bytes.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

std::vector<std::uint8_t> hand_block() {
  test::LeBytes w;
  w.u32(0xA9B4FFFFu).u32(1);
  // terrain word i = (scenery i%32) << 11 | (type i%32) << 2 | road i%4
  for (int i = 0; i < 81; ++i) {
    w.u16(static_cast<std::uint16_t>(((i % 32) << 11) | (((i + 3) % 32) << 2) | (i % 4)));
  }
  for (int i = 0; i < 81; ++i) w.u8(static_cast<std::uint8_t>(3 * i));
  w.u8(0);  // pad to 252
  return w.b;
}

TEST(Landblock, DecodesSpecLayout) {
  auto bytes = hand_block();
  ASSERT_EQ(bytes.size(), 252u);
  auto b = decode_landblock(bytes);
  ASSERT_TRUE(b.ok()) << b.error().message;
  EXPECT_EQ(b->id, 0xA9B4FFFFu);
  EXPECT_EQ(b->block_x(), 0xA9);
  EXPECT_EQ(b->block_y(), 0xB4);
  EXPECT_EQ(b->has_objects, 1u);
  // vertex (x=2, y=5): i = 9*2 + 5 = 23 (CLandBlockStruct::UnPack, docs/dat.md "Records")
  int i = Landblock::index(2, 5);
  EXPECT_EQ(i, 23);
  EXPECT_EQ(b->road(i), 23 % 4);
  EXPECT_EQ(b->type(i), 26);
  EXPECT_EQ(b->scenery(i), 23);
  EXPECT_EQ(b->height[i], 69);
  EXPECT_EQ(b->height[80], 240);
}

TEST(Landblock, EncodeOfDecodeIsExact) {
  auto bytes = hand_block();
  auto b = decode_landblock(bytes);
  ASSERT_TRUE(b.ok());
  EXPECT_EQ(encode_landblock(*b), bytes);
}

TEST(Landblock, TruncatedRecordNamesOffset) {
  auto bytes = hand_block();
  bytes.resize(200);
  auto b = decode_landblock(bytes);
  ASSERT_FALSE(b.ok());
  EXPECT_EQ(b.error().code, ErrorCode::kTruncated);
  EXPECT_NE(b.error().message.find("0xA9B4FFFF"), std::string::npos) << b.error().message;
  EXPECT_NE(b.error().message.find("byte offset 200"), std::string::npos) << b.error().message;
  EXPECT_FALSE(decode_landblock({}).ok());
}

TEST(Landblock, SyntheticNeighboursShareEdges) {
  // The synthetic world samples one global height function, so block (x, y)'s east edge
  // (vertex x = 8) equals block (x+1, y)'s west edge (x = 0), and likewise north/south.
  Landblock a = synthetic_landblock(10, 20);
  Landblock east = synthetic_landblock(11, 20);
  Landblock north = synthetic_landblock(10, 21);
  int varied = 0;
  for (int k = 0; k < 9; ++k) {
    EXPECT_EQ(a.height[Landblock::index(8, k)], east.height[Landblock::index(0, k)]);
    EXPECT_EQ(a.height[Landblock::index(k, 8)], north.height[Landblock::index(k, 0)]);
    EXPECT_EQ(a.terrain[Landblock::index(8, k)], east.terrain[Landblock::index(0, k)]);
  }
  for (int i = 1; i < 81; ++i) varied += a.height[i] != a.height[0];
  EXPECT_GT(varied, 0);
  EXPECT_EQ(a.id, landblock_id(10, 20));
  auto back = decode_landblock(encode_landblock(a));
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(*back, a);
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
