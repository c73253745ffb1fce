// decode_texture for the uncompressed formats: golden pixels worked out by hand from the rules
// of docs/assets.md "Decoding to RGBA" (each derivation beside its case), the palette rules,
// and the errors.
#include <gtest/gtest.h>

#include <array>
#include <string>
#include <vector>

#include "aclight/texture.hpp"
#include "assets/hex_bytes.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

using Px = std::array<int, 4>;

RenderSurface surface(PixelFormat f, std::uint32_t w, std::uint32_t h, const std::string& hex,
                      std::uint32_t palette_id = 0) {
  return RenderSurface{0x06000100u, 0, w, h, f, test::hex_bytes(hex), palette_id};
}

std::vector<Px> pixels(const RgbaImage& img) {
  std::vector<Px> out;
  for (std::size_t i = 0; i + 3 < img.rgba.size(); i += 4) {
    out.push_back({img.rgba[i], img.rgba[i + 1], img.rgba[i + 2], img.rgba[i + 3]});
  }
  return out;
}

std::vector<Px> decode(const RenderSurface& s, const Palette* p = nullptr,
                       const TextureDecodeOptions& o = {}) {
  auto img = decode_texture(s, p, o);
  EXPECT_TRUE(img.ok()) << img.error().message;
  if (!img.ok()) return {};
  EXPECT_EQ(img->width, static_cast<int>(s.width));
  EXPECT_EQ(img->height, static_cast<int>(s.height));
  return pixels(*img);
}

TEST(TextureDecode, R8G8B8) {
  // Bytes b, g, r: 10 20 30 → (0x30, 0x20, 0x10) = (48, 32, 16), no alpha mask → 255.
  EXPECT_EQ(decode(surface(PixelFormat::kR8G8B8, 1, 1, "10 20 30")),
            (std::vector<Px>{{48, 32, 16, 255}}));
}

TEST(TextureDecode, A8R8G8B8AndX8R8G8B8) {
  // Bytes b, g, r, a: 10 20 30 40 → (48, 32, 16, 64); X8: the fourth byte is ignored → 255.
  EXPECT_EQ(decode(surface(PixelFormat::kA8R8G8B8, 1, 1, "10 20 30 40")),
            (std::vector<Px>{{48, 32, 16, 64}}));
  EXPECT_EQ(decode(surface(PixelFormat::kX8R8G8B8, 1, 1, "10 20 30 40")),
            (std::vector<Px>{{48, 32, 16, 255}}));
}

TEST(TextureDecode, R5G6B5ByBitReplication) {
  // 0xF81F (bytes 1F F8): R = 31 → (31 << 3) | (31 >> 2) = 255, G = 0, B = 31 → 255.
  // 0x8410 (bytes 10 84): R = 0b10000 = 16 → 128 | 4 = 132; G = 0b100000 = 32 → (32 << 2) |
  // (32 >> 4) = 130; B = 16 → 132. Plain shifts would give 128/128/128.
  // 0x07E0 (bytes E0 07): G = 63 → 252 | 3 = 255.
  EXPECT_EQ(decode(surface(PixelFormat::kR5G6B5, 3, 1, "1F F8 10 84 E0 07")),
            (std::vector<Px>{{255, 0, 255, 255}, {132, 130, 132, 255}, {0, 255, 0, 255}}));
}

TEST(TextureDecode, X1R5G5B5AndA1R5G5B5) {
  // 0x4210 (bytes 10 42): R bits 14-10 = 0b10000 = 16 → 132, G bits 9-5 = 16 → 132,
  // B = 16 → 132. The top bit is ignored by X1 (→ A 255) and is the alpha of A1 (1 → 255).
  // 0xFC00 (bytes 00 FC): R = 31 → 255, top bit 1. 0x7C00 (00 7C): R = 31, top bit 0 → A1 alpha 0.
  EXPECT_EQ(decode(surface(PixelFormat::kX1R5G5B5, 3, 1, "10 42 00 FC 00 7C")),
            (std::vector<Px>{{132, 132, 132, 255}, {255, 0, 0, 255}, {255, 0, 0, 255}}));
  EXPECT_EQ(decode(surface(PixelFormat::kA1R5G5B5, 3, 1, "10 42 00 FC 00 7C")),
            (std::vector<Px>{{132, 132, 132, 0}, {255, 0, 0, 255}, {255, 0, 0, 0}}));
}

TEST(TextureDecode, A4R4G4B4AndX4R4G4B4) {
  // 0x8F42 (bytes 42 8F): A = 8 → 8 × 17 = 136, R = 15 → 255, G = 4 → 68, B = 2 → 34.
  EXPECT_EQ(decode(surface(PixelFormat::kA4R4G4B4, 1, 1, "42 8F")),
            (std::vector<Px>{{255, 68, 34, 136}}));
  EXPECT_EQ(decode(surface(PixelFormat::kX4R4G4B4, 1, 1, "42 8F")),
            (std::vector<Px>{{255, 68, 34, 255}}));
}

TEST(TextureDecode, A8AndLscapeAlphaAreBlackWithAlpha) {
  // The retail blit from an A8 source fills black and copies alpha: (0, 0, 0, a).
  EXPECT_EQ(decode(surface(PixelFormat::kA8, 2, 1, "7F FF")),
            (std::vector<Px>{{0, 0, 0, 127}, {0, 0, 0, 255}}));
  EXPECT_EQ(decode(surface(PixelFormat::kCustomLscapeAlpha, 2, 1, "C8 00")),
            (std::vector<Px>{{0, 0, 0, 200}, {0, 0, 0, 0}}));
}

TEST(TextureDecode, TenBitFormats) {
  // Word 0xBFF80001 (bytes 01 00 F8 BF): bits 31-30 = 2, bits 29-20 = 0x3FF, bits 19-10 = 0x200,
  // bits 9-0 = 1. Alpha 2 bits → 2 × 85 = 170. 10-bit channels → round(c·255/1023):
  // 0x3FF → 255, 0x200 = 512 → 127.62 → 128, 1 → 0.25 → 0.
  // A2B10G10R10: B = 0x3FF, G = 0x200, R = 1 → (0, 128, 255, 170).
  // A2R10G10B10: R = 0x3FF, G = 0x200, B = 1 → (255, 128, 0, 170).
  EXPECT_EQ(decode(surface(PixelFormat::kA2B10G10R10, 1, 1, "01 00 F8 BF")),
            (std::vector<Px>{{0, 128, 255, 170}}));
  EXPECT_EQ(decode(surface(PixelFormat::kA2R10G10B10, 1, 1, "01 00 F8 BF")),
            (std::vector<Px>{{255, 128, 0, 170}}));
}

TEST(TextureDecode, ByteOrderRgbaFormats) {
  // A8B8G8R8 and CUSTOM_A8B8G8R8: word 0x40302010, R 0xFF → 0x10, G → 0x20, B → 0x30,
  // A → 0x40: bytes r, g, b, a.
  EXPECT_EQ(decode(surface(PixelFormat::kA8B8G8R8, 1, 1, "10 20 30 40")),
            (std::vector<Px>{{16, 32, 48, 64}}));
  EXPECT_EQ(decode(surface(PixelFormat::kCustomA8B8G8R8, 1, 1, "10 20 30 40")),
            (std::vector<Px>{{16, 32, 48, 64}}));
  EXPECT_EQ(decode(surface(PixelFormat::kX8B8G8R8, 1, 1, "10 20 30 40")),
            (std::vector<Px>{{16, 32, 48, 255}}));
  // CUSTOM_R8G8B8A8: R 0xFF000000 → 0x40, G 0xFF0000 → 0x30, B 0xFF00 → 0x20, A 0xFF → 0x10.
  EXPECT_EQ(decode(surface(PixelFormat::kCustomR8G8B8A8, 1, 1, "10 20 30 40")),
            (std::vector<Px>{{64, 48, 32, 16}}));
  // CUSTOM_B8G8R8: R 0xFF → 0x10, G 0xFF00 → 0x20, B 0xFF0000 → 0x30.
  EXPECT_EQ(decode(surface(PixelFormat::kCustomB8G8R8, 1, 1, "10 20 30")),
            (std::vector<Px>{{16, 32, 48, 255}}));
}

TEST(TextureDecode, LscapeR8G8B8ByRetailDescriptorAndSwitch) {
  // Retail descriptor: R8G8B8's masks, bytes b, g, r → 10 20 30 = (48, 32, 16).
  const RenderSurface s = surface(PixelFormat::kCustomLscapeR8G8B8, 1, 1, "10 20 30");
  EXPECT_EQ(decode(s), (std::vector<Px>{{48, 32, 16, 255}}));
  TextureDecodeOptions rgb;
  rgb.lscape_byte_order = LscapeByteOrder::kRgb;  // the other implementations' reading
  EXPECT_EQ(decode(s, nullptr, rgb), (std::vector<Px>{{16, 32, 48, 255}}));
}

TEST(TextureDecode, RowsAreTopToBottomWithoutPadding) {
  // 3 × 2 R8G8B8: 18 bytes, row 0 then row 1, no row padding to 4.
  const auto px = decode(surface(PixelFormat::kR8G8B8, 3, 2,
                                 "00 00 01  00 00 02  00 00 03  00 00 04  00 00 05  00 00 06"));
  ASSERT_EQ(px.size(), 6u);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(px[i][0], i + 1);
}

const Palette kTwoColours{0x04000001u, {0xFF000000u, 0xFFFF8000u}};

TEST(TextureDecode, Index16WorkedExample) {
  // docs/assets.md: texels 0, 1 against (black, orange): non-clipmap → (0, 0, 0, 255),
  // (255, 128, 0, 255); clipmap → both transparent (indices < 8).
  const RenderSurface s = surface(PixelFormat::kIndex16, 2, 1, "00 00 01 00", 0x04000001u);
  EXPECT_EQ(decode(s, &kTwoColours), (std::vector<Px>{{0, 0, 0, 255}, {255, 128, 0, 255}}));
  TextureDecodeOptions clip;
  clip.clipmap = true;
  EXPECT_EQ(decode(s, &kTwoColours, clip), (std::vector<Px>{{0, 0, 0, 0}, {0, 0, 0, 0}}));
}

TEST(TextureDecode, PaletteAlphaForcedUnlessClipmap) {
  // 16 colours: entry i = 0x40112233 + i·0x10000 (alpha 0x40). Texel 9 → 0x401A2233 → RGB
  // (0x1A, 0x22, 0x33). Non-clipmap: X8R8G8B8 combine → alpha 255. Clipmap: index 9 ≥ 8 keeps
  // the palette alpha 0x40 = 64; index 7 is transparent black.
  Palette p{0x04000010u, {}};
  for (std::uint32_t i = 0; i < 16; ++i) p.colors.push_back(0x40112233u + i * 0x10000u);
  const RenderSurface s = surface(PixelFormat::kP8, 2, 1, "09 07", 0x04000010u);
  EXPECT_EQ(decode(s, &p), (std::vector<Px>{{0x1A, 0x22, 0x33, 255}, {0x18, 0x22, 0x33, 255}}));
  TextureDecodeOptions clip;
  clip.clipmap = true;
  EXPECT_EQ(decode(s, &p, clip), (std::vector<Px>{{0x1A, 0x22, 0x33, 64}, {0, 0, 0, 0}}));
}

TEST(TextureDecode, Expansion256To2048) {
  // 256 colours, entry i = 0xFF0000ii (blue = i). Expanded: index v reads entry v >> 3.
  Palette p{0x04000020u, {}};
  for (std::uint32_t i = 0; i < 256; ++i) p.colors.push_back(0xFF000000u | i);
  // INDEX16 texels 291 (bytes 23 01), 2047 (FF 07), 2048 (00 08):
  //   expanded: 291 >> 3 = 36 → (0, 0, 36); 2047 >> 3 = 255; 2048 is past the 2048 entries →
  //   the error colour (255, 0, 255, 255).
  //   switch off: 291 is past the 256 entries → error colour; so are 2047 and 2048.
  const RenderSurface s = surface(PixelFormat::kIndex16, 3, 1, "23 01 FF 07 00 08", p.id);
  const Px err{255, 0, 255, 255};
  EXPECT_EQ(decode(s, &p), (std::vector<Px>{{0, 0, 36, 255}, {0, 0, 255, 255}, err}));
  TextureDecodeOptions off;
  off.expand_256_palette = false;
  EXPECT_EQ(decode(s, &p, off), (std::vector<Px>{err, err, err}));
  // P8 byte 200: expanded → entry 25; switch off → entry 200.
  const RenderSurface p8 = surface(PixelFormat::kP8, 1, 1, "C8", p.id);
  EXPECT_EQ(decode(p8, &p), (std::vector<Px>{{0, 0, 25, 255}}));
  EXPECT_EQ(decode(p8, &p, off), (std::vector<Px>{{0, 0, 200, 255}}));
  // Clipmap with the expansion: index 7 (entry 0) is transparent, 8 (entry 1) keeps alpha 255.
  TextureDecodeOptions clip;
  clip.clipmap = true;
  EXPECT_EQ(decode(surface(PixelFormat::kIndex16, 2, 1, "07 00 08 00", p.id), &p, clip),
            (std::vector<Px>{{0, 0, 0, 0}, {0, 0, 1, 255}}));
}

TEST(TextureDecode, OutOfRangeIndexGetsTheConfiguredErrorColour) {
  const RenderSurface s = surface(PixelFormat::kP8, 1, 1, "05", 0x04000001u);
  TextureDecodeOptions o;
  o.out_of_range_color = 0x80102030u;  // → (0x10, 0x20, 0x30, 0x80)
  EXPECT_EQ(decode(s, &kTwoColours, o), (std::vector<Px>{{16, 32, 48, 128}}));
}

TEST(TextureDecode, LargeIndex16UsesTheSameRules) {
  // From 2^20 texels on, the lookup table covers every u16 index (texture_indexed.cpp); the
  // rules must not change. 1024 × 1024 texels cycling through 0, 1, 5 and 0xFFFF against the
  // two-colour palette: black, orange, then two indices past its end → the error colour.
  // Clipmap: 0, 1 and 5 are below 8 → transparent; 0xFFFF → the error colour.
  RenderSurface s{0x06000101u, 0, 1024, 1024, PixelFormat::kIndex16, {}, 0x04000001u};
  const std::uint16_t cycle[4] = {0, 1, 5, 0xFFFF};
  for (int i = 0; i < 1024 * 1024; ++i) {
    s.data.push_back(static_cast<std::uint8_t>(cycle[i % 4]));
    s.data.push_back(static_cast<std::uint8_t>(cycle[i % 4] >> 8));
  }
  const std::vector<Px> plain{
      {0, 0, 0, 255}, {255, 128, 0, 255}, {255, 0, 255, 255}, {255, 0, 255, 255}};
  const std::vector<Px> clip{{0, 0, 0, 0}, {0, 0, 0, 0}, {0, 0, 0, 0}, {255, 0, 255, 255}};
  TextureDecodeOptions clipmap;
  clipmap.clipmap = true;
  for (const auto& [options, expected] :
       {std::pair{TextureDecodeOptions{}, plain}, std::pair{clipmap, clip}}) {
    const auto px = decode(s, &kTwoColours, options);
    ASSERT_EQ(px.size(), 1024u * 1024u);
    for (std::size_t i = 0; i < px.size(); ++i) ASSERT_EQ(px[i], expected[i % 4]) << i;
  }
}

TEST(TextureDecode, MissingPaletteIsAnErrorNamingThePaletteAndOffset) {
  const RenderSurface s = surface(PixelFormat::kIndex16, 2, 1, "00 00 01 00", 0x04000001u);
  auto img = decode_texture(s, nullptr);
  ASSERT_FALSE(img.ok());
  EXPECT_EQ(img.error().code, ErrorCode::kNotFound);
  const std::string& m = img.error().message;
  EXPECT_NE(m.find("0x06000100"), std::string::npos) << m;
  EXPECT_NE(m.find("0x04000001"), std::string::npos) << m;
  EXPECT_NE(m.find("byte offset 28"), std::string::npos) << m;  // 24 + 4 data bytes
}

TEST(TextureDecode, ShortDataAndBadSizesAreErrors) {
  // 2 × 2 R5G6B5 needs 8 bytes; a hand-built struct with 6 must not be read past its end.
  auto short_data =
      decode_texture(surface(PixelFormat::kR5G6B5, 2, 2, "00 00 00 00 00 00"), nullptr);
  ASSERT_FALSE(short_data.ok());
  EXPECT_EQ(short_data.error().code, ErrorCode::kTruncated);
  EXPECT_NE(short_data.error().message.find("needs 8"), std::string::npos);
  // Zero-sized and over-large images are refused before allocating.
  EXPECT_FALSE(decode_texture(surface(PixelFormat::kR8G8B8, 0, 5, ""), nullptr).ok());
  RenderSurface huge = surface(PixelFormat::kA8, 40000, 1, "");
  huge.data.resize(40000);
  auto too_wide = decode_texture(huge, nullptr);
  ASSERT_FALSE(too_wide.ok());
  EXPECT_NE(too_wide.error().message.find("40000 × 1"), std::string::npos);
  TextureDecodeOptions small;
  small.max_pixels = 15;
  EXPECT_FALSE(
      decode_texture(surface(PixelFormat::kA8, 4, 4, std::string(32, '0')), nullptr, small).ok());
}

TEST(TextureDecode, DepthBumpAndUnknownFormatsAreUnsupported) {
  for (PixelFormat f : {PixelFormat::kD16, PixelFormat::kD24S8, PixelFormat::kV8U8,
                        PixelFormat::kR3G3B2, static_cast<PixelFormat>(0x777)}) {
    RenderSurface s = surface(f, 1, 1, "00 00 00 00");
    auto img = decode_texture(s, nullptr);
    ASSERT_FALSE(img.ok());
    EXPECT_EQ(img.error().code, ErrorCode::kUnsupported);
    EXPECT_NE(img.error().message.find("0x06000100"), std::string::npos);
    EXPECT_FALSE(pixel_format_is_decodable(f));
  }
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
