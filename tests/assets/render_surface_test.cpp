// RenderSurface records, the size rule and the pixel-format table (docs/assets.md
// "RenderSurface", "Pixel formats").
#include <gtest/gtest.h>

#include <string>

#include "aclight/texture.hpp"
#include "assets/hex_bytes.hpp"
#include "records/le_bytes.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

// docs/assets.md worked examples, 32 bytes each.
const char* kDxt1 =
    "01 00 00 06  00 00 00 00  04 00 00 00  04 00 00 00  44 58 54 31  08 00 00 00"
    "1F 00 00 F8  E4 E4 E4 E4";
const char* kIndex16 =
    "02 00 00 06  00 00 00 00  02 00 00 00  01 00 00 00  65 00 00 00  04 00 00 00"
    "00 00 01 00  01 00 00 04";

TEST(RenderSurface, Dxt1WorkedExample) {
  const auto bytes = test::hex_bytes(kDxt1);
  auto s = decode_render_surface(bytes);
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_EQ(s->id, 0x06000001u);
  EXPECT_EQ(s->data_category, 0u);
  EXPECT_EQ(s->width, 4u);
  EXPECT_EQ(s->height, 4u);
  EXPECT_EQ(s->format, PixelFormat::kDxt1);  // bytes 44 58 54 31 spell "DXT1"
  EXPECT_EQ(s->data, test::hex_bytes("1F 00 00 F8 E4 E4 E4 E4"));
  EXPECT_EQ(s->default_palette_id, 0u);  // no palette field for DXT1

  RenderSurface built{
      0x06000001u, 0, 4, 4, PixelFormat::kDxt1, test::hex_bytes("1F 00 00 F8 E4 E4 E4 E4"), 0};
  EXPECT_EQ(encode_render_surface(built), bytes);
}

TEST(RenderSurface, Index16WorkedExample) {
  const auto bytes = test::hex_bytes(kIndex16);
  auto s = decode_render_surface(bytes);
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_EQ(s->width, 2u);
  EXPECT_EQ(s->height, 1u);
  EXPECT_EQ(s->format, PixelFormat::kIndex16);
  EXPECT_EQ(s->data, test::hex_bytes("00 00 01 00"));
  EXPECT_EQ(s->default_palette_id, 0x04000001u);

  RenderSurface built{0x06000002u, 0, 2, 1, PixelFormat::kIndex16, test::hex_bytes("00 00 01 00"),
                      0x04000001u};
  EXPECT_EQ(encode_render_surface(built), bytes);
}

TEST(RenderSurface, EndOfRetailVectors) {
  // 0x06000164: category 6 (UI), 20 × 20 R8G8B8, 1200 bytes (20·20·24/8), no palette field:
  // 24 header bytes + 1200 = 1224.
  test::LeBytes ui;
  ui.u32(0x06000164u).u32(6).u32(20).u32(20).u32(0x14).u32(1200);
  for (int i = 0; i < 1200; ++i) ui.u8(static_cast<std::uint8_t>(i * 7));
  ASSERT_EQ(ui.size(), 1224u);
  auto a = decode_render_surface(ui.b);
  ASSERT_TRUE(a.ok()) << a.error().message;
  EXPECT_EQ(a->data_category, 6u);
  EXPECT_EQ(a->format, PixelFormat::kR8G8B8);
  EXPECT_EQ(a->data.size(), 1200u);
  EXPECT_EQ(encode_render_surface(*a), ui.b);

  // 0x06007364: category 4, 512 × 512 INDEX16, 524288 bytes (512·512·16/8), palette
  // 0x0400007E: 24 + 524288 + 4 = 524316 bytes.
  test::LeBytes obj;
  obj.u32(0x06007364u).u32(4).u32(512).u32(512).u32(0x65).u32(524288);
  for (int i = 0; i < 512 * 512; ++i) obj.u16(static_cast<std::uint16_t>(i & 0x7FF));
  obj.u32(0x0400007Eu);
  ASSERT_EQ(obj.size(), 524316u);
  auto b = decode_render_surface(obj.b);
  ASSERT_TRUE(b.ok()) << b.error().message;
  EXPECT_EQ(b->data_category, 4u);
  EXPECT_EQ(b->format, PixelFormat::kIndex16);
  EXPECT_EQ(b->default_palette_id, 0x0400007Eu);
  EXPECT_EQ(encode_render_surface(*b), obj.b);
}

test::LeBytes header(std::uint32_t w, std::uint32_t h, std::uint32_t format, std::uint32_t len) {
  test::LeBytes b;
  b.u32(0x06000042u).u32(0).u32(w).u32(h).u32(format).u32(len);
  return b;
}

TEST(RenderSurface, SizeRuleViolationNamesIdOffsetAndNumbers) {
  // 4 × 4 R5G6B5 needs 4·4·16/8 = 32 bytes; 31 are declared (and present).
  test::LeBytes b = header(4, 4, 0x17, 31);
  for (int i = 0; i < 31; ++i) b.u8(0);
  auto s = decode_render_surface(b.b);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().code, ErrorCode::kBadValue);
  const std::string& m = s.error().message;
  EXPECT_NE(m.find("0x06000042"), std::string::npos) << m;
  EXPECT_NE(m.find("byte offset 20"), std::string::npos) << m;
  EXPECT_NE(m.find("= 32"), std::string::npos) << m;
  EXPECT_NE(m.find("R5G6B5"), std::string::npos) << m;
}

TEST(RenderSurface, OverflowingSizesAreRejectedNotWrapped) {
  // 0xFFFFFFFF² · 32 / 8 wraps a 64-bit product; the rule must not accept a small length.
  test::LeBytes b = header(0xFFFFFFFFu, 0xFFFFFFFFu, 0x15, 4);
  b.u32(0);
  auto s = decode_render_surface(b.b);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().code, ErrorCode::kBadValue);
  // 0x80000000 × 2 × 32 / 8 = 2^34: more than any u32 length.
  test::LeBytes c = header(0x80000000u, 2, 0x15, 0);
  EXPECT_FALSE(decode_render_surface(c.b).ok());
  EXPECT_EQ(*render_surface_expected_length(PixelFormat::kA8R8G8B8, 0x80000000u, 2),
            std::uint64_t{1} << 34);
}

TEST(RenderSurface, DataLengthLargerThanTheRecordIsRejectedBeforeCopying) {
  test::LeBytes b = header(1024, 1024, 0x15, 4 * 1024 * 1024);
  b.u32(0);
  auto s = decode_render_surface(b.b);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().code, ErrorCode::kBadCount);
  EXPECT_NE(s.error().message.find("byte offset 20"), std::string::npos) << s.error().message;
}

TEST(RenderSurface, UnknownFormatsNeedLengthZeroAndJpegAnyLength) {
  // Formats the descriptor table rejects have bpp 0: only data_length 0 passes the rule.
  test::LeBytes unknown = header(8, 8, 0x1B /* R3G3B2 */, 0);
  auto a = decode_render_surface(unknown.b);
  ASSERT_TRUE(a.ok()) << a.error().message;
  EXPECT_EQ(encode_render_surface(*a), unknown.b);
  test::LeBytes unknown_data = header(8, 8, 0x12345, 1);
  unknown_data.u8(0);
  EXPECT_FALSE(decode_render_surface(unknown_data.b).ok());
  // CUSTOM_RAW_JPEG (flag 0x10): the length is free, the record's size is not checked.
  test::LeBytes jpeg = header(1, 1, 0x1F4, 5);
  for (int i = 0; i < 5; ++i) jpeg.u8(static_cast<std::uint8_t>(i));
  auto j = decode_render_surface(jpeg.b);
  ASSERT_TRUE(j.ok()) << j.error().message;
  EXPECT_EQ(j->data.size(), 5u);
  EXPECT_EQ(encode_render_surface(*j), jpeg.b);
}

TEST(RenderSurface, PaletteIdOnlyForIndexedFormats) {
  // A P8 record without its trailing palette id is truncated at the end of its data.
  test::LeBytes p8 = header(2, 2, 0x29, 4);
  p8.u32(0x03020100u);
  auto s = decode_render_surface(p8.b);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().code, ErrorCode::kTruncated);
  EXPECT_NE(s.error().message.find("default_palette_id at byte offset 28"), std::string::npos)
      << s.error().message;
  // An R8G8B8 record followed by 4 more bytes has trailing bytes (no palette field).
  test::LeBytes rgb = header(1, 1, 0x14, 3);
  rgb.u8(1).u8(2).u8(3).u32(0x04000001u);
  auto t = decode_render_surface(rgb.b);
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.error().message.find("byte offset 27"), std::string::npos) << t.error().message;
}

TEST(RenderSurface, TruncatedHeader) {
  auto s = decode_render_surface(test::hex_bytes("01 00 00 06 00 00 00 00 04 00"));
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().code, ErrorCode::kTruncated);
  EXPECT_NE(s.error().message.find("width at byte offset 8"), std::string::npos)
      << s.error().message;
}

TEST(PixelFormat, NamesAreTheListedOnes) {
  EXPECT_STREQ(pixel_format_name(PixelFormat::kDxt1), "DXT1");
  EXPECT_STREQ(pixel_format_name(PixelFormat::kP8), "P8");
  EXPECT_STREQ(pixel_format_name(PixelFormat::kR5G6B5), "R5G6B5");
  EXPECT_STREQ(pixel_format_name(PixelFormat::kIndex16), "INDEX16");
  EXPECT_STREQ(pixel_format_name(PixelFormat::kCustomLscapeR8G8B8), "CUSTOM_LSCAPE_R8G8B8");
  EXPECT_STREQ(pixel_format_name(PixelFormat::kCustomRawJpeg), "CUSTOM_RAW_JPEG");
  EXPECT_STREQ(pixel_format_name(PixelFormat::kD16Lockable), "D16_LOCKABLE");
  EXPECT_STREQ(pixel_format_name(PixelFormat::kG8R8G8B8), "G8R8_G8B8");
  EXPECT_STREQ(pixel_format_name(0x35545844u), "DXT5");
  EXPECT_STREQ(pixel_format_name(0x14u), "R8G8B8");
  EXPECT_STREQ(pixel_format_name(0u), "UNKNOWN");
  EXPECT_STREQ(pixel_format_name(0x7FFFFFFFu), "INVALID");
  EXPECT_EQ(pixel_format_name(0x1234u), nullptr);
}

TEST(PixelFormat, RetailBitsPerPixel) {
  EXPECT_EQ(pixel_format_bits_per_pixel(PixelFormat::kR8G8B8), 24u);
  EXPECT_EQ(pixel_format_bits_per_pixel(PixelFormat::kA8R8G8B8), 32u);
  EXPECT_EQ(pixel_format_bits_per_pixel(PixelFormat::kR5G6B5), 16u);
  EXPECT_EQ(pixel_format_bits_per_pixel(PixelFormat::kA8), 8u);
  EXPECT_EQ(pixel_format_bits_per_pixel(PixelFormat::kP8), 8u);
  EXPECT_EQ(pixel_format_bits_per_pixel(PixelFormat::kIndex16), 16u);
  EXPECT_EQ(pixel_format_bits_per_pixel(PixelFormat::kCustomLscapeR8G8B8), 24u);
  EXPECT_EQ(pixel_format_bits_per_pixel(PixelFormat::kCustomLscapeAlpha), 8u);
  EXPECT_EQ(pixel_format_bits_per_pixel(PixelFormat::kDxt1), 4u);
  EXPECT_EQ(pixel_format_bits_per_pixel(PixelFormat::kDxt3), 8u);
  EXPECT_EQ(pixel_format_bits_per_pixel(PixelFormat::kDxt5), 8u);
  EXPECT_EQ(pixel_format_bits_per_pixel(PixelFormat::kD24S8), 32u);
  EXPECT_EQ(pixel_format_bits_per_pixel(PixelFormat::kR3G3B2), 0u);
  EXPECT_EQ(pixel_format_bits_per_pixel(PixelFormat::kCustomRawJpeg), 0u);
  EXPECT_EQ(pixel_format_bits_per_pixel(static_cast<PixelFormat>(0x999)), 0u);
  // 4 × 4 DXT1: 16 · 4 / 8 = 8 bytes, one block.
  EXPECT_EQ(*render_surface_expected_length(PixelFormat::kDxt1, 4, 4), 8u);
  EXPECT_FALSE(render_surface_expected_length(PixelFormat::kCustomRawJpeg, 4, 4).has_value());
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
