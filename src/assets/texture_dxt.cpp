// DXT1-DXT5 block decoding (docs/assets.md "DXT"), the standard BC1-BC3 rules as Direct3D 9
// samples them:
//   - colour endpoints are R5G6B5, widened by bit replication (5 bits (c << 3) | (c >> 2),
//     6 bits (c << 2) | (c >> 4));
//   - DXT1 with c0 > c1 (as u16): four opaque colours c0, c1, (2c0 + c1)/3, (c0 + 2c1)/3;
//     c0 <= c1: three colours c0, c1, (c0 + c1)/2 and index 3 = transparent black (0, 0, 0, 0),
//     the 1-bit alpha D3D9 decodes for every DXT1 texture;
//   - DXT3/DXT5 colour blocks always use the four-colour rule;
//   - DXT3 alpha: 16 explicit 4-bit values (low nibble first), widened × 17;
//   - DXT5 alpha: a0, a1 and 3-bit indices; a0 > a1: a0, a1 and six mixes (7−i)/7, i/7;
//     else a0, a1, four mixes (5−i)/5, i/5, then 0 and 255.
// The mixes are computed on the 8-bit endpoints in integers and rounded per DxtRounding:
// kNearest adds half the divisor before dividing ((2a + b + 1) / 3, (a + b + 1) / 2,
// (…·a0 + …·a1 + 3) / 7, (… + 2) / 5); kTruncate divides without it (libsquish's results).
// Texel (x, y) of a block uses index bits 2(4y + x) … +1 (3(4y + x) … +2 for DXT5 alpha).
// DXT2/DXT4 (premultiplied) decode as DXT3/DXT5: D3D9 returns the stored colours.
#include <algorithm>

#include "assets/texture_internal.hpp"

namespace aclight::assets {

namespace {

struct Rgb {
  std::uint32_t r, g, b;
};

Rgb widen_565(std::uint16_t c) {
  const std::uint32_t r5 = c >> 11, g6 = (c >> 5) & 63u, b5 = c & 31u;
  return {(r5 << 3) | (r5 >> 2), (g6 << 2) | (g6 >> 4), (b5 << 3) | (b5 >> 2)};
}

std::uint32_t word(std::uint32_t r, std::uint32_t g, std::uint32_t b, std::uint32_t a) {
  return r | (g << 8) | (b << 16) | (a << 24);
}

// The four colours of a colour block as RGBA words. `dxt1` allows the three-colour mode.
void colour_table(const std::uint8_t* block, bool dxt1, std::uint32_t half, std::uint32_t third,
                  std::uint32_t out[4]) {
  const std::uint16_t c0 = detail::load_u16_le(block), c1 = detail::load_u16_le(block + 2);
  const Rgb a = widen_565(c0), b = widen_565(c1);
  out[0] = word(a.r, a.g, a.b, 255);
  out[1] = word(b.r, b.g, b.b, 255);
  if (!dxt1 || c0 > c1) {
    out[2] = word((2 * a.r + b.r + third) / 3, (2 * a.g + b.g + third) / 3,
                  (2 * a.b + b.b + third) / 3, 255);
    out[3] = word((a.r + 2 * b.r + third) / 3, (a.g + 2 * b.g + third) / 3,
                  (a.b + 2 * b.b + third) / 3, 255);
  } else {
    out[2] = word((a.r + b.r + half) / 2, (a.g + b.g + half) / 2, (a.b + b.b + half) / 2, 255);
    out[3] = 0;  // transparent black
  }
}

// The 16 alphas of a DXT3 (explicit) or DXT5 (interpolated) alpha block, in texel order.
void explicit_alphas(const std::uint8_t* block, std::uint8_t alpha[16]) {
  const std::uint64_t bits = detail::load_u64_le(block);
  for (int t = 0; t < 16; ++t)
    alpha[t] = static_cast<std::uint8_t>(((bits >> (4 * t)) & 15u) * 17u);
}

void interpolated_alphas(const std::uint8_t* block, bool nearest, std::uint8_t alpha[16]) {
  const std::uint32_t a0 = block[0], a1 = block[1];
  std::uint32_t table[8] = {a0, a1, 0, 0, 0, 0, 0, 255};
  if (a0 > a1) {
    for (std::uint32_t i = 1; i <= 6; ++i)
      table[i + 1] = ((7 - i) * a0 + i * a1 + (nearest ? 3 : 0)) / 7;
  } else {
    for (std::uint32_t i = 1; i <= 4; ++i)
      table[i + 1] = ((5 - i) * a0 + i * a1 + (nearest ? 2 : 0)) / 5;
    table[6] = 0;
  }
  std::uint64_t bits = 0;
  for (int k = 0; k < 6; ++k) bits |= std::uint64_t{block[2 + k]} << (8 * k);
  for (int t = 0; t < 16; ++t) alpha[t] = static_cast<std::uint8_t>(table[(bits >> (3 * t)) & 7u]);
}

}  // namespace

void decode_dxt_texels(PixelFormat format, DxtRounding rounding, const std::uint8_t* data,
                       std::uint32_t width, std::uint32_t height, std::uint8_t* out) {
  const bool dxt1 = format == PixelFormat::kDxt1;
  const bool dxt5 = format == PixelFormat::kDxt4 || format == PixelFormat::kDxt5;
  const bool nearest = rounding == DxtRounding::kNearest;
  const std::uint32_t half = nearest ? 1 : 0, third = nearest ? 1 : 0;
  const std::uint64_t block_bytes = dxt_block_bytes(format);
  const std::uint32_t bw = (width + 3) / 4, bh = (height + 3) / 4;
  const std::size_t row_bytes = std::size_t{width} * 4;
  std::uint32_t colours[4];
  std::uint8_t alpha[16];
  for (std::uint32_t by = 0; by < bh; ++by) {
    for (std::uint32_t bx = 0; bx < bw; ++bx, data += block_bytes) {
      const std::uint8_t* colour_block = dxt1 ? data : data + 8;
      colour_table(colour_block, dxt1, half, third, colours);
      const std::uint32_t indices = detail::load_u32_le(colour_block + 4);
      if (!dxt1) {
        if (dxt5) {
          interpolated_alphas(data, nearest, alpha);
        } else {
          explicit_alphas(data, alpha);
        }
      }
      const std::uint32_t x0 = bx * 4, y0 = by * 4;
      const std::uint32_t nx = std::min(4u, width - x0), ny = std::min(4u, height - y0);
      std::uint8_t* block_out = out + std::size_t{y0} * row_bytes + std::size_t{x0} * 4;
      for (std::uint32_t y = 0; y < ny; ++y) {
        std::uint8_t* p = block_out + y * row_bytes;
        for (std::uint32_t x = 0; x < nx; ++x) {
          const std::uint32_t t = 4 * y + x;
          std::uint32_t w = colours[(indices >> (2 * t)) & 3u];
          if (!dxt1) w = (w & 0x00FFFFFFu) | (std::uint32_t{alpha[t]} << 24);
          store_rgba_word(p + 4 * x, w);
        }
      }
    }
  }
}

}  // namespace aclight::assets
