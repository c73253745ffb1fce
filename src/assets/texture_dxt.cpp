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

#include "assets/dxt_colour.hpp"
#include "assets/texture_internal.hpp"

namespace aclight::assets {

namespace {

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

enum class Kind { kDxt1, kDxt3, kDxt5 };

// All blocks of the image, specialised per kind so that the full-block path has no tests in
// its inner loop; blocks cut by the right or bottom edge (sizes not a multiple of 4) are written
// texel by texel.
// `partial_only`: the whole blocks are already decoded (texture_dxt1_ssse3.cpp); only the
// blocks cut by the edges remain.
template <Kind K>
void decode_blocks(const std::uint8_t* data, std::uint32_t width, std::uint32_t height,
                   bool nearest, bool partial_only, std::uint8_t* out) {
  constexpr std::size_t kBlockBytes = K == Kind::kDxt1 ? 8 : 16;
  const std::uint32_t half = nearest ? 1 : 0, third = nearest ? 1 : 0;
  const std::uint32_t bw = (width + 3) / 4, bh = (height + 3) / 4;
  const std::size_t row_bytes = std::size_t{width} * 4;
  std::uint32_t colours[4];
  std::uint8_t alpha[16];
  for (std::uint32_t by = 0; by < bh; ++by) {
    std::uint8_t* block_row = out + std::size_t{by} * 4 * row_bytes;
    const std::uint32_t ny = std::min(4u, height - by * 4);
    for (std::uint32_t bx = 0; bx < bw; ++bx, data += kBlockBytes) {
      const std::uint32_t nx = std::min(4u, width - bx * 4);
      if (partial_only && nx == 4 && ny == 4) continue;
      const std::uint8_t* colour_block = K == Kind::kDxt1 ? data : data + 8;
      colour_table(colour_block, K == Kind::kDxt1, half, third, colours);
      const std::uint32_t indices = detail::load_u32_le(colour_block + 4);
      if constexpr (K == Kind::kDxt3) explicit_alphas(data, alpha);
      if constexpr (K == Kind::kDxt5) interpolated_alphas(data, nearest, alpha);
      std::uint8_t* block_out = block_row + std::size_t{bx} * 16;
      if (nx == 4 && ny == 4) {
        // Each texel is stored on its own: assembling a row in a local array and copying it
        // out as 16 bytes stalls on store-to-load forwarding.
        for (std::uint32_t y = 0; y < 4; ++y) {
          const std::uint32_t row = indices >> (8 * y);
          std::uint8_t* p = block_out + y * row_bytes;
          for (std::uint32_t x = 0; x < 4; ++x) {
            std::uint32_t w = colours[(row >> (2 * x)) & 3u];
            if constexpr (K != Kind::kDxt1) {
              w = (w & 0x00FFFFFFu) | (std::uint32_t{alpha[4 * y + x]} << 24);
            }
            store_rgba_word(p + 4 * x, w);
          }
        }
        continue;
      }
      for (std::uint32_t y = 0; y < ny; ++y) {
        for (std::uint32_t x = 0; x < nx; ++x) {
          const std::uint32_t t = 4 * y + x;
          std::uint32_t w = colours[(indices >> (2 * t)) & 3u];
          if constexpr (K != Kind::kDxt1) w = (w & 0x00FFFFFFu) | (std::uint32_t{alpha[t]} << 24);
          store_rgba_word(block_out + y * row_bytes + 4 * x, w);
        }
      }
    }
  }
}

}  // namespace

void decode_dxt_texels(PixelFormat format, DxtRounding rounding, const std::uint8_t* data,
                       std::uint32_t width, std::uint32_t height, std::uint8_t* out,
                       bool allow_simd) {
  const bool nearest = rounding == DxtRounding::kNearest;
  switch (format) {
    case PixelFormat::kDxt1: {
      const bool done =
          allow_simd && decode_dxt1_whole_blocks_ssse3(data, width, height, nearest, out);
      decode_blocks<Kind::kDxt1>(data, width, height, nearest, done, out);
      break;
    }
    case PixelFormat::kDxt2:
    case PixelFormat::kDxt3:
      decode_blocks<Kind::kDxt3>(data, width, height, nearest, false, out);
      break;
    default:
      decode_blocks<Kind::kDxt5>(data, width, height, nearest, false, out);
      break;
  }
}

}  // namespace aclight::assets
