// Palette records and the 256 → 2048 expansion (docs/assets.md "Palette").
#include "aclight/palette.hpp"

#include <gtest/gtest.h>

#include "assets/hex_bytes.hpp"
#include "records/le_bytes.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

// docs/assets.md worked example: palette 0x04000001 with two colours, 16 bytes.
const char* kTwoColours = "01 00 00 04  02 00 00 00  00 00 00 FF  00 80 FF FF";

TEST(Palette, WorkedExampleDecodes) {
  auto p = decode_palette(test::hex_bytes(kTwoColours));
  ASSERT_TRUE(p.ok()) << p.error().message;
  EXPECT_EQ(p->id, 0x04000001u);
  // Bytes B, G, R, A: 00 00 00 FF = 0xFF000000 (black); 00 80 FF FF = 0xFFFF8000 (R 255, G 128).
  EXPECT_EQ(p->colors, (std::vector<std::uint32_t>{0xFF000000u, 0xFFFF8000u}));
}

TEST(Palette, WorkedExampleEncodesByteForByte) {
  Palette p{0x04000001u, {0xFF000000u, 0xFFFF8000u}};
  EXPECT_EQ(encode_palette(p), test::hex_bytes(kTwoColours));
}

TEST(Palette, EmptyPaletteRoundTrips) {
  const auto bytes = test::hex_bytes("05 00 00 04 00 00 00 00");
  auto p = decode_palette(bytes);
  ASSERT_TRUE(p.ok()) << p.error().message;
  EXPECT_TRUE(p->colors.empty());
  EXPECT_EQ(encode_palette(*p), bytes);
}

TEST(Palette, CountLargerThanTheRecordIsRejectedBeforeAllocating) {
  // num_colors 0x40000000 would need 4 GiB; the record has 4 bytes after the count.
  auto p = decode_palette(test::hex_bytes("01 00 00 04  00 00 00 40  00 00 00 FF"));
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.error().code, ErrorCode::kBadCount);
  EXPECT_NE(p.error().message.find("0x04000001"), std::string::npos) << p.error().message;
  EXPECT_NE(p.error().message.find("byte offset 4"), std::string::npos) << p.error().message;
}

TEST(Palette, TruncationAndTrailingBytesNameTheOffset) {
  auto truncated = decode_palette(test::hex_bytes("01 00 00 04 01 00"));
  ASSERT_FALSE(truncated.ok());
  EXPECT_EQ(truncated.error().code, ErrorCode::kTruncated);
  EXPECT_NE(truncated.error().message.find("byte offset 4"), std::string::npos);

  auto trailing = decode_palette(test::hex_bytes("01 00 00 04 00 00 00 00 AA"));
  ASSERT_FALSE(trailing.ok());
  EXPECT_EQ(trailing.error().code, ErrorCode::kBadValue);
  EXPECT_NE(trailing.error().message.find("byte offset 8"), std::string::npos)
      << trailing.error().message;
}

TEST(Palette, LookupTableExpandsExactly256Entries) {
  Palette p;
  for (std::uint32_t i = 0; i < 256; ++i) p.colors.push_back(0xFF000000u | i);
  const auto table = palette_lookup_table(p);
  ASSERT_EQ(table.size(), 2048u);
  // Palette::InitLoad: entry i fills 8i … 8i+7, so index v reads entry v >> 3.
  EXPECT_EQ(table[0], 0xFF000000u);
  EXPECT_EQ(table[7], 0xFF000000u);
  EXPECT_EQ(table[8], 0xFF000001u);
  EXPECT_EQ(table[291], 0xFF000000u | (291 >> 3));  // 36
  EXPECT_EQ(table[2047], 0xFF0000FFu);
  // The switch off, and any other size: unchanged.
  EXPECT_EQ(palette_lookup_table(p, false), p.colors);
  Palette small{1, {1, 2, 3}};
  EXPECT_EQ(palette_lookup_table(small), small.colors);
  p.colors.push_back(0);  // 257 entries
  EXPECT_EQ(palette_lookup_table(p).size(), 257u);
}

TEST(Palette, EndOfRetailSizesRoundTrip) {
  // EoR palettes hold 256 or 2048 colours.
  for (std::uint32_t n : {256u, 2048u}) {
    test::LeBytes b;
    b.u32(0x0400007Eu).u32(n);
    for (std::uint32_t i = 0; i < n; ++i) b.u32(0x80000000u + i * 2654435761u);
    auto p = decode_palette(b.b);
    ASSERT_TRUE(p.ok()) << p.error().message;
    EXPECT_EQ(p->colors.size(), n);
    EXPECT_EQ(encode_palette(*p), b.b);
  }
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
