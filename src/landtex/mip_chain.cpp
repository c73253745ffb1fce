// The terrain texture's mip chain (docs/terrain-texture.md "Mipmaps"): ImgTex::CreateD3DTexture
// asks for min(4, 1 + floor(log2 N)) levels and fills the lower ones with D3DXFilterTexture
// (BOX | MIRROR), whose statically linked MMX path computes floor((p00 + p01 + p10 + p11 + 2) / 4)
// per byte.
#include <algorithm>

#include "aclight/landtex_merge.hpp"

namespace aclight {

namespace {

int level_count(std::uint32_t n, int max_levels) {
  int log2 = 0;
  while ((n >> (log2 + 1)) != 0) ++log2;
  return std::max(1, std::min(max_levels, 1 + log2));
}

void halve_into(const RgbaImage& in, RgbaImage& out) {
  out.width = std::max(1, in.width / 2);
  out.height = std::max(1, in.height / 2);
  out.rgba.resize(static_cast<std::size_t>(out.width) * out.height * 4);
  const std::size_t in_row = static_cast<std::size_t>(in.width) * 4;
  for (int y = 0; y < out.height; ++y) {
    // An edge of 1 mirrors its last texel (BOX | MIRROR).
    const std::uint8_t* r0 = in.rgba.data() + std::min(2 * y, in.height - 1) * in_row;
    const std::uint8_t* r1 = in.rgba.data() + std::min(2 * y + 1, in.height - 1) * in_row;
    std::uint8_t* o = out.rgba.data() + static_cast<std::size_t>(y) * out.width * 4;
    const int step = in.width > 1 ? 4 : 0;
    for (int x = 0; x < out.width; ++x, o += 4) {
      const std::size_t c0 = static_cast<std::size_t>(2 * x) * 4;
      for (int k = 0; k < 4; ++k) {
        const unsigned sum = r0[c0 + k] + r0[c0 + step + k] + r1[c0 + k] + r1[c0 + step + k];
        o[k] = static_cast<std::uint8_t>((sum + 2u) >> 2);
      }
    }
  }
}

}  // namespace

std::vector<RgbaImage> mip_chain(const RgbaImage& level0, int max_levels) {
  std::vector<RgbaImage> chain;
  chain.push_back(level0);
  const int levels = level_count(
      static_cast<std::uint32_t>(std::max(1, std::max(level0.width, level0.height))), max_levels);
  chain.resize(static_cast<std::size_t>(levels));
  for (int i = 1; i < levels; ++i) halve_into(chain[i - 1], chain[i]);
  return chain;
}

void mip_levels_into(const RgbaImage& level0, std::vector<RgbaImage>& out, int max_levels) {
  const int levels = level_count(
      static_cast<std::uint32_t>(std::max(1, std::max(level0.width, level0.height))), max_levels);
  out.resize(static_cast<std::size_t>(levels - 1));
  for (int i = 1; i < levels; ++i) halve_into(i == 1 ? level0 : out[i - 2], out[i - 1]);
}

std::size_t mip_chain_bytes(std::uint32_t n, int max_levels) {
  std::size_t bytes = 0;
  std::uint32_t s = n;
  for (int i = 0; i < level_count(n, max_levels); ++i) {
    bytes += static_cast<std::size_t>(s) * s * 4;
    s = std::max<std::uint32_t>(1, s / 2);
  }
  return bytes;
}

}  // namespace aclight
