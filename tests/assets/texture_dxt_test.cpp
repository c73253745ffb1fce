// DXT1/DXT3/DXT5 blocks (docs/assets.md "DXT"): hand-computed blocks in both rounding modes,
// then libsquish as an independent decoder: with DxtRounding::kTruncate the two must agree on
// every byte, with kNearest (the default) within 1 on the interpolated values only.
#include <gtest/gtest.h>
#include <squish.h>

#include <array>
#include <cstdlib>
#include <random>
#include <vector>

#include "aclight/texture.hpp"
#include "assets/hex_bytes.hpp"
#include "assets/texture_internal.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

using Px = std::array<int, 4>;

std::vector<Px> decode(PixelFormat f, std::uint32_t w, std::uint32_t h,
                       const std::vector<std::uint8_t>& data,
                       DxtRounding rounding = DxtRounding::kNearest) {
  RenderSurface s{0x06000200u, 0, w, h, f, data, 0};
  TextureDecodeOptions o;
  o.dxt_rounding = rounding;
  auto img = decode_texture(s, nullptr, o);
  EXPECT_TRUE(img.ok()) << img.error().message;
  std::vector<Px> out;
  if (!img.ok()) return out;
  for (std::size_t i = 0; i < img->rgba.size(); i += 4) {
    out.push_back({img->rgba[i], img->rgba[i + 1], img->rgba[i + 2], img->rgba[i + 3]});
  }
  return out;
}

TEST(TextureDxt, Dxt1ThreeColourWorkedExample) {
  // docs/assets.md: c0 = 0x001F (blue (0, 0, 255)), c1 = 0xF800 (red (255, 0, 0)); c0 <= c1 →
  // three-colour mode. Each row's index byte E4 = 0b11100100 gives texels 0, 1, 2, 3.
  // c2 = (c0 + c1) / 2 = (127.5, 0, 127.5): nearest (255 + 1) / 2 = 128, truncated 127.
  // Index 3 = transparent black.
  const auto block = test::hex_bytes("1F 00 00 F8 E4 E4 E4 E4");
  const auto nearest = decode(PixelFormat::kDxt1, 4, 4, block);
  const auto truncated = decode(PixelFormat::kDxt1, 4, 4, block, DxtRounding::kTruncate);
  ASSERT_EQ(nearest.size(), 16u);
  for (int y = 0; y < 4; ++y) {
    EXPECT_EQ(nearest[4 * y + 0], (Px{0, 0, 255, 255}));
    EXPECT_EQ(nearest[4 * y + 1], (Px{255, 0, 0, 255}));
    EXPECT_EQ(nearest[4 * y + 2], (Px{128, 0, 128, 255}));
    EXPECT_EQ(nearest[4 * y + 3], (Px{0, 0, 0, 0}));
    EXPECT_EQ(truncated[4 * y + 2], (Px{127, 0, 127, 255}));
    EXPECT_EQ(truncated[4 * y + 3], (Px{0, 0, 0, 0}));
  }
}

TEST(TextureDxt, Dxt1FourColourAndIndexLayout) {
  // c0 = 0x0800: R5 = 1 → (1 << 3) | (1 >> 2) = 8; c1 = 0x0000. c0 > c1 → four opaque colours:
  // c2 = (2·8 + 0)/3 = 5.33 → 5 (both modes); c3 = (8 + 0)/3 = 2.67 → nearest 3, truncated 2.
  // Index bytes, one per row: E4 → 0,1,2,3; 1B = 0b00011011 → 3,2,1,0; AA → 2,2,2,2; 55 → 1s.
  const auto block = test::hex_bytes("00 08 00 00 E4 1B AA 55");
  const Px c0{8, 0, 0, 255}, c1{0, 0, 0, 255}, c2{5, 0, 0, 255}, c3n{3, 0, 0, 255},
      c3t{2, 0, 0, 255};
  EXPECT_EQ(decode(PixelFormat::kDxt1, 4, 4, block),
            (std::vector<Px>{c0, c1, c2, c3n, c3n, c2, c1, c0, c2, c2, c2, c2, c1, c1, c1, c1}));
  EXPECT_EQ(decode(PixelFormat::kDxt1, 4, 4, block, DxtRounding::kTruncate),
            (std::vector<Px>{c0, c1, c2, c3t, c3t, c2, c1, c0, c2, c2, c2, c2, c1, c1, c1, c1}));
  // White/black: c2 = (2·255 + 0 + 1)/3 = 170, c3 = (255 + 1)/3 = 85 (510/3 and 255/3 exactly).
  const auto grey = decode(PixelFormat::kDxt1, 4, 4, test::hex_bytes("FF FF 00 00 E4 E4 E4 E4"));
  EXPECT_EQ(grey[2], (Px{170, 170, 170, 255}));
  EXPECT_EQ(grey[3], (Px{85, 85, 85, 255}));
}

TEST(TextureDxt, Dxt1EqualEndpointsUseThreeColourMode) {
  // c0 == c1 counts as c0 <= c1: index 3 is transparent even though the colours are equal.
  const auto px = decode(PixelFormat::kDxt1, 4, 4, test::hex_bytes("FF FF FF FF FF 00 00 00"));
  EXPECT_EQ(px[0], (Px{0, 0, 0, 0}));  // first row byte FF: indices 3,3,3,3
  EXPECT_EQ(px[4], (Px{255, 255, 255, 255}));
}

TEST(TextureDxt, Dxt3ExplicitAlphaAndFourColourBlock) {
  // Alpha bytes F0 18 then zeros: row 0 nibbles (low first) 0, F, 8, 1 → × 17 = 0, 255, 136, 17;
  // every other texel 0. Colour block c0 = 0x001F (blue) < c1 = 0xF800 (red), yet DXT3 always
  // uses four colours: c2 = (2·(0,0,255) + (255,0,0))/3 = (85, 0, 170), c3 = (170, 0, 85) —
  // 255/3 and 510/3 exactly, the same in both modes.
  const auto block = test::hex_bytes("F0 18 00 00 00 00 00 00  1F 00 00 F8 E4 E4 E4 E4");
  for (DxtRounding r : {DxtRounding::kNearest, DxtRounding::kTruncate}) {
    const auto px = decode(PixelFormat::kDxt3, 4, 4, block, r);
    EXPECT_EQ(px[0], (Px{0, 0, 255, 0}));
    EXPECT_EQ(px[1], (Px{255, 0, 0, 255}));
    EXPECT_EQ(px[2], (Px{85, 0, 170, 136}));
    EXPECT_EQ(px[3], (Px{170, 0, 85, 17}));
    EXPECT_EQ(px[7], (Px{170, 0, 85, 0}));
  }
  // DXT2 (premultiplied) decodes as DXT3.
  EXPECT_EQ(decode(PixelFormat::kDxt2, 4, 4, block), decode(PixelFormat::kDxt3, 4, 4, block));
}

TEST(TextureDxt, Dxt5EightAndSixValueAlpha) {
  // Alpha indices: texel t uses index t & 7, i.e. 0..7 twice: 48 bits 0xFAC688 0xFAC688 as
  // bytes 88 C6 FA 88 C6 FA. Colour block all white (c0 = c1 = 0xFFFF, indices 0).
  const std::string white = "FF FF FF FF 00 00 00 00";
  // a0 = 255 > a1 = 0: eight values a0, a1, then ((7 − i)·255 + i·0)/7 for i = 1..6:
  //   exact 218.57, 182.14, 145.71, 109.29, 72.86, 36.43
  //   nearest 219, 182, 146, 109, 73, 36; truncated 218, 182, 145, 109, 72, 36.
  const auto eight = test::hex_bytes("FF 00 88 C6 FA 88 C6 FA " + white);
  const std::vector<int> eight_nearest{255, 0, 219, 182, 146, 109, 73, 36};
  const std::vector<int> eight_truncated{255, 0, 218, 182, 145, 109, 72, 36};
  // a0 = 1 <= a1 = 2: six values a0, a1, ((5 − i)·1 + i·2)/5 for i = 1..4, then 0, 255:
  //   exact 1.2, 1.4, 1.6, 1.8 → nearest 1, 1, 2, 2; truncated 1, 1, 1, 1.
  const auto six = test::hex_bytes("01 02 88 C6 FA 88 C6 FA " + white);
  const std::vector<int> six_nearest{1, 2, 1, 1, 2, 2, 0, 255};
  const std::vector<int> six_truncated{1, 2, 1, 1, 1, 1, 0, 255};
  const auto en = decode(PixelFormat::kDxt5, 4, 4, eight);
  const auto et = decode(PixelFormat::kDxt5, 4, 4, eight, DxtRounding::kTruncate);
  const auto sn = decode(PixelFormat::kDxt5, 4, 4, six);
  const auto st = decode(PixelFormat::kDxt5, 4, 4, six, DxtRounding::kTruncate);
  for (int t = 0; t < 16; ++t) {
    EXPECT_EQ(en[t], (Px{255, 255, 255, eight_nearest[t & 7]})) << t;
    EXPECT_EQ(et[t][3], eight_truncated[t & 7]) << t;
    EXPECT_EQ(sn[t][3], six_nearest[t & 7]) << t;
    EXPECT_EQ(st[t][3], six_truncated[t & 7]) << t;
  }
  EXPECT_EQ(decode(PixelFormat::kDxt4, 4, 4, six), sn);  // DXT4 decodes as DXT5
}

TEST(TextureDxt, BlocksAreRowMajorAndPartialBlocksCrop) {
  // 8 × 4 DXT1: two blocks left to right, solid red then solid blue (indices 0).
  const auto two = test::hex_bytes("00 F8 00 00 00 00 00 00  1F 00 00 00 00 00 00 00");
  const auto px = decode(PixelFormat::kDxt1, 8, 4, two);
  ASSERT_EQ(px.size(), 32u);
  EXPECT_EQ(px[3], (Px{255, 0, 0, 255}));
  EXPECT_EQ(px[4], (Px{0, 0, 255, 255}));
  EXPECT_EQ(px[8 * 3 + 7], (Px{0, 0, 255, 255}));
  // A hand-built 6 × 2 struct: ceil(6/4) × ceil(2/4) = 2 blocks, texels outside are dropped.
  const auto cropped = decode(PixelFormat::kDxt1, 6, 2, two);
  ASSERT_EQ(cropped.size(), 12u);
  EXPECT_EQ(cropped[3], (Px{255, 0, 0, 255}));
  EXPECT_EQ(cropped[4], (Px{0, 0, 255, 255}));
  EXPECT_EQ(cropped[6], (Px{255, 0, 0, 255}));  // row 1 starts with the red block again
  // Too few blocks for the size is an error, not a read past the data.
  RenderSurface s{0x06000201u, 0, 8, 8, PixelFormat::kDxt1, two, 0};
  auto img = decode_texture(s, nullptr);
  ASSERT_FALSE(img.ok());
  EXPECT_NE(img.error().message.find("needs 32"), std::string::npos) << img.error().message;
}

TEST(TextureDxt, VectorPathGivesTheScalarPathsBytes) {
  // texture_dxt1_ssse3.cpp decodes whole DXT1 blocks where the CPU allows; it must match the
  // scalar decoder byte for byte, in both rounding modes, including the edge blocks of a size
  // that is not a multiple of 4 (decoded by the scalar path after the vector one).
  std::mt19937 rng(99);
  const std::uint32_t w = 70, h = 38;  // 18 × 10 blocks, the last column and row partial
  std::vector<std::uint8_t> data(18 * 10 * 8);
  for (auto& b : data) b = static_cast<std::uint8_t>(rng());
  for (DxtRounding r : {DxtRounding::kNearest, DxtRounding::kTruncate}) {
    std::vector<std::uint8_t> vector_out(w * h * 4, 1), scalar_out(w * h * 4, 2);
    assets::decode_dxt_texels(PixelFormat::kDxt1, r, data.data(), w, h, vector_out.data(), true);
    assets::decode_dxt_texels(PixelFormat::kDxt1, r, data.data(), w, h, scalar_out.data(), false);
    EXPECT_EQ(vector_out, scalar_out);
  }
}

// libsquish, block by block, against decode_texture for random blocks.
void compare_with_libsquish(PixelFormat f, int squish_flag, std::size_t block_bytes) {
  std::mt19937 rng(1234);
  int nearest_differences = 0;
  for (int n = 0; n < 3000; ++n) {
    std::vector<std::uint8_t> block(block_bytes);
    for (auto& b : block) b = static_cast<std::uint8_t>(rng());
    if (n % 4 == 0 && f != PixelFormat::kDxt1) std::swap(block[0], block[1]);
    std::uint8_t ref[64];
    squish::Decompress(ref, block.data(), squish_flag);
    const auto truncated = decode(f, 4, 4, block, DxtRounding::kTruncate);
    const auto nearest = decode(f, 4, 4, block, DxtRounding::kNearest);
    ASSERT_EQ(truncated.size(), 16u);
    for (int t = 0; t < 16; ++t) {
      for (int c = 0; c < 4; ++c) {
        const int r = ref[4 * t + c];
        ASSERT_EQ(truncated[t][c], r) << "block " << n << " texel " << t << " channel " << c;
        ASSERT_LE(std::abs(nearest[t][c] - r), 1) << "block " << n << " texel " << t;
        nearest_differences += nearest[t][c] != r;
      }
    }
  }
  // The two rounding rules are really different on random data.
  EXPECT_GT(nearest_differences, 100);
}

TEST(TextureDxt, Dxt1AgreesWithLibsquish) {
  compare_with_libsquish(PixelFormat::kDxt1, squish::kDxt1, 8);
}
TEST(TextureDxt, Dxt3AgreesWithLibsquish) {
  compare_with_libsquish(PixelFormat::kDxt3, squish::kDxt3, 16);
}
TEST(TextureDxt, Dxt5AgreesWithLibsquish) {
  compare_with_libsquish(PixelFormat::kDxt5, squish::kDxt5, 16);
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
