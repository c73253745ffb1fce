// The mask-described pixel formats to RGBA8 (docs/assets.md "Decoding to RGBA"): the retail
// client converts these with its descriptor masks (PixelOp::ConvertPixel, SurfaceWindow::Blit)
// or hands them to Direct3D. Each channel is (word & mask) >> shift, widened to 8 bits by bit
// replication — (c << (8 − n)) | (c >> (2n − 8)), i.e. 5 bits → (c << 3) | (c >> 2), 6 bits →
// (c << 2) | (c >> 4), 4 bits → c × 17, 2 bits → c × 85, 1 bit → c × 255 — the expansion D3D
// hardware performs. 10-bit channels (A2R10G10B10, A2B10G10R10) are narrowed to the nearest
// 8-bit value, round(c · 255 / 1023), as a UNORM conversion does. A channel without a mask is
// 0 for colour (the retail blit from an A8 source fills black) and 255 for alpha.
#include <array>
#include <bit>

#include "assets/texture_internal.hpp"

namespace aclight::assets {

namespace {

struct MaskFormat {
  unsigned bytes;  // per texel, read as a little-endian word
  std::uint32_t r, g, b, a;
};

MaskFormat mask_format(PixelFormat f, LscapeByteOrder lscape) {
  using F = PixelFormat;
  switch (f) {
    case F::kR8G8B8:
      return {3, 0xFF0000u, 0xFF00u, 0xFFu, 0};
    case F::kA8R8G8B8:
      return {4, 0xFF0000u, 0xFF00u, 0xFFu, 0xFF000000u};
    case F::kX8R8G8B8:
      return {4, 0xFF0000u, 0xFF00u, 0xFFu, 0};
    case F::kR5G6B5:
      return {2, 0xF800u, 0x07E0u, 0x001Fu, 0};
    case F::kX1R5G5B5:
      return {2, 0x7C00u, 0x03E0u, 0x001Fu, 0};
    case F::kA1R5G5B5:
      return {2, 0x7C00u, 0x03E0u, 0x001Fu, 0x8000u};
    case F::kA4R4G4B4:
      return {2, 0x0F00u, 0x00F0u, 0x000Fu, 0xF000u};
    case F::kX4R4G4B4:
      return {2, 0x0F00u, 0x00F0u, 0x000Fu, 0};
    case F::kA8:
    case F::kCustomLscapeAlpha:
      return {1, 0, 0, 0, 0xFFu};
    case F::kA2B10G10R10:
      return {4, 0x000003FFu, 0x000FFC00u, 0x3FF00000u, 0xC0000000u};
    case F::kA2R10G10B10:
      return {4, 0x3FF00000u, 0x000FFC00u, 0x000003FFu, 0xC0000000u};
    case F::kA8B8G8R8:
    case F::kCustomA8B8G8R8:
      return {4, 0xFFu, 0xFF00u, 0xFF0000u, 0xFF000000u};
    case F::kX8B8G8R8:
      return {4, 0xFFu, 0xFF00u, 0xFF0000u, 0};
    case F::kCustomR8G8B8A8:
      return {4, 0xFF000000u, 0xFF0000u, 0xFF00u, 0xFFu};
    case F::kCustomB8G8R8:
      return {3, 0xFFu, 0xFF00u, 0xFF0000u, 0};
    case F::kCustomLscapeR8G8B8:
      // The retail descriptor has R8G8B8's masks (bytes B, G, R); the switch reads R, G, B.
      return lscape == LscapeByteOrder::kRetailBgr ? MaskFormat{3, 0xFF0000u, 0xFF00u, 0xFFu, 0}
                                                   : MaskFormat{3, 0xFFu, 0xFF00u, 0xFF0000u, 0};
    default:
      return {0, 0, 0, 0, 0};
  }
}

// One channel: its shift and an n-bit → 8-bit table (n ≤ 10).
struct Channel {
  std::uint32_t mask = 0;
  int shift = 0;
  std::array<std::uint8_t, 1024> expand{};
};

std::uint8_t widen(std::uint32_t c, int n) {
  if (n > 8) {
    const std::uint32_t m = (1u << n) - 1;
    return static_cast<std::uint8_t>((c * 255u * 2u + m) / (2u * m));  // round(c·255/m)
  }
  // Bit replication: repeat the n bits until 8 or more are filled, keep the top 8.
  std::uint32_t v = 0;
  int bits = 0;
  while (bits < 8) {
    v = (v << n) | c;
    bits += n;
  }
  return static_cast<std::uint8_t>(v >> (bits - 8));
}

Channel make_channel(std::uint32_t mask, std::uint8_t absent) {
  Channel ch;
  ch.mask = mask;
  if (mask == 0) {
    ch.expand[0] = absent;
    return ch;
  }
  ch.shift = std::countr_zero(mask);
  const int n = std::popcount(mask);
  for (std::uint32_t c = 0; c < (1u << n); ++c) ch.expand[c] = widen(c, n);
  return ch;
}

}  // namespace

void decode_mask_texels(PixelFormat format, LscapeByteOrder lscape, const std::uint8_t* data,
                        std::uint64_t texels, std::uint8_t* out) {
  const MaskFormat mf = mask_format(format, lscape);
  const Channel r = make_channel(mf.r, 0), g = make_channel(mf.g, 0), b = make_channel(mf.b, 0),
                a = make_channel(mf.a, 255);
  for (std::uint64_t i = 0; i < texels; ++i, data += mf.bytes, out += 4) {
    std::uint32_t word = 0;
    for (unsigned k = 0; k < mf.bytes; ++k) word |= std::uint32_t{data[k]} << (8 * k);
    out[0] = r.expand[(word & r.mask) >> r.shift];
    out[1] = g.expand[(word & g.mask) >> g.shift];
    out[2] = b.expand[(word & b.mask) >> b.shift];
    out[3] = a.expand[(word & a.mask) >> a.shift];
  }
}

}  // namespace aclight::assets
