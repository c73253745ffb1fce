// SurfaceTexture records and the level choice of ImgTex::GetSurfaceDID (docs/assets.md
// "SurfaceTexture").
#include <gtest/gtest.h>

#include "aclight/texture.hpp"
#include "assets/hex_bytes.hpp"
#include "records/le_bytes.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

// docs/assets.md worked example: 0x05000001 with one level 0x06000001, 17 bytes.
const char* kOneLevel = "01 00 00 05  00 00 00 00  02  01 00 00 00  01 00 00 06";

TEST(SurfaceTexture, WorkedExampleDecodes) {
  const auto bytes = test::hex_bytes(kOneLevel);
  ASSERT_EQ(bytes.size(), 17u);
  auto t = decode_surface_texture(bytes);
  ASSERT_TRUE(t.ok()) << t.error().message;
  EXPECT_EQ(t->id, 0x05000001u);
  EXPECT_EQ(t->data_category, 0u);
  EXPECT_EQ(t->texture_type, 2);
  EXPECT_EQ(t->levels, std::vector<std::uint32_t>{0x06000001u});
}

TEST(SurfaceTexture, WorkedExampleEncodesByteForByte) {
  SurfaceTexture t{0x05000001u, 0, 2, {0x06000001u}};
  EXPECT_EQ(encode_surface_texture(t), test::hex_bytes(kOneLevel));
}

TEST(SurfaceTexture, EndOfRetailVectorWithTheSameLevelTwice) {
  // EoR 0x050023BF: category 0, texture type 2, two levels naming the same RenderSurface. That
  // RenderSurface's id is not quoted; 0x06001234 stands for it.
  test::LeBytes b;
  b.u32(0x050023BFu).u32(0).u8(2).u32(2).u32(0x06001234u).u32(0x06001234u);
  auto t = decode_surface_texture(b.b);
  ASSERT_TRUE(t.ok()) << t.error().message;
  EXPECT_EQ(t->levels, (std::vector<std::uint32_t>{0x06001234u, 0x06001234u}));
  EXPECT_EQ(encode_surface_texture(*t), b.b);
  EXPECT_EQ(*surface_texture_level(*t), 0x06001234u);
}

TEST(SurfaceTexture, TextureTypeIsKeptAsRead) {
  // Retail ignores the byte and writes 2; a byte-exact round trip keeps what was there.
  test::LeBytes b;
  b.u32(0x05000002u).u32(7).u8(5).u32(0);
  auto t = decode_surface_texture(b.b);
  ASSERT_TRUE(t.ok()) << t.error().message;
  EXPECT_EQ(t->texture_type, 5);
  EXPECT_EQ(t->data_category, 7u);
  EXPECT_EQ(encode_surface_texture(*t), b.b);
}

TEST(SurfaceTexture, LevelChoice) {
  SurfaceTexture one{1, 0, 2, {0x06000010u}};
  SurfaceTexture two{2, 0, 2, {0x06000020u, 0x06000021u}};
  EXPECT_EQ(*surface_texture_level(one), 0x06000010u);
  EXPECT_EQ(*surface_texture_level(one, true), 0x06000010u);
  EXPECT_EQ(*surface_texture_level(two), 0x06000020u);        // high detail
  EXPECT_EQ(*surface_texture_level(two, true), 0x06000021u);  // "drop high detail"
  for (std::size_t n : {0u, 3u}) {
    SurfaceTexture bad{0x05000003u, 0, 2, std::vector<std::uint32_t>(n, 0x06000001u)};
    auto level = surface_texture_level(bad);
    ASSERT_FALSE(level.ok());
    EXPECT_NE(level.error().message.find("0x05000003"), std::string::npos);
  }
}

TEST(SurfaceTexture, BadInputNamesIdAndOffset) {
  auto huge = decode_surface_texture(test::hex_bytes("01 00 00 05 00 00 00 00 02 FF FF FF FF"));
  ASSERT_FALSE(huge.ok());
  EXPECT_EQ(huge.error().code, ErrorCode::kBadCount);
  EXPECT_NE(huge.error().message.find("0x05000001"), std::string::npos);
  EXPECT_NE(huge.error().message.find("byte offset 9"), std::string::npos) << huge.error().message;

  // One level announced, one byte of it present: the count cannot fit.
  auto short_list =
      decode_surface_texture(test::hex_bytes("01 00 00 05 00 00 00 00 02 01 00 00 00 01"));
  ASSERT_FALSE(short_list.ok());
  EXPECT_EQ(short_list.error().code, ErrorCode::kBadCount);

  auto cut = decode_surface_texture(test::hex_bytes("01 00 00 05 00 00"));
  ASSERT_FALSE(cut.ok());
  EXPECT_EQ(cut.error().code, ErrorCode::kTruncated);
  EXPECT_NE(cut.error().message.find("data_category at byte offset 4"), std::string::npos)
      << cut.error().message;
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
