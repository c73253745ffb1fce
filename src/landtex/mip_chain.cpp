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

RgbaImage halve(const RgbaImage& in) {
  RgbaImage out;
  out.width = std::max(1, in.width / 2);
  out.height = std::max(1, in.height / 2);
  out.rgba.resize(static_cast<std::size_t>(out.width) * out.height * 4);
  for (int y = 0; y < out.height; ++y) {
    const int y0 = std::min(2 * y, in.height - 1), y1 = std::min(2 * y + 1, in.height - 1);
    for (int x = 0; x < out.width; ++x) {
      const int x0 = std::min(2 * x, in.width - 1), x1 = std::min(2 * x + 1, in.width - 1);
      const auto at = [&](int xx, int yy) {
        return in.rgba.data() + (static_cast<std::size_t>(yy) * in.width + xx) * 4;
      };
      const std::uint8_t *a = at(x0, y0), *b = at(x1, y0), *c = at(x0, y1), *d = at(x1, y1);
      std::uint8_t* o = out.rgba.data() + (static_cast<std::size_t>(y) * out.width + x) * 4;
      for (int k = 0; k < 4; ++k) {
        o[k] = static_cast<std::uint8_t>((a[k] + b[k] + c[k] + d[k] + 2u) / 4u);
      }
    }
  }
  return out;
}

}  // namespace

std::vector<RgbaImage> mip_chain(const RgbaImage& level0, int max_levels) {
  std::vector<RgbaImage> chain;
  chain.push_back(level0);
  const int levels = level_count(
      static_cast<std::uint32_t>(std::max(1, std::max(level0.width, level0.height))), max_levels);
  for (int i = 1; i < levels; ++i) chain.push_back(halve(chain.back()));
  return chain;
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
