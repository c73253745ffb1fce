// The colour half of a DXT block (src/assets/texture_dxt.cpp and texture_dxt1_ssse3.cpp share
// it, so that both paths compute the same four colours): R5G6B5 endpoints widened by bit
// replication and the two interpolation modes, rounded per DxtRounding.
#pragma once

#include <cstdint>

#include "common/bytes.hpp"

namespace aclight::assets {

struct Rgb {
  std::uint32_t r, g, b;
};

inline Rgb widen_565(std::uint16_t c) {
  const std::uint32_t r5 = c >> 11, g6 = (c >> 5) & 63u, b5 = c & 31u;
  return {(r5 << 3) | (r5 >> 2), (g6 << 2) | (g6 >> 4), (b5 << 3) | (b5 >> 2)};
}

inline std::uint32_t word(std::uint32_t r, std::uint32_t g, std::uint32_t b, std::uint32_t a) {
  return r | (g << 8) | (b << 16) | (a << 24);
}

// The four colours of a colour block as RGBA words. `dxt1` allows the three-colour mode. Both
// modes are computed and one is selected without a branch: in DXT1 data the mode changes from
// block to block, and a mispredicted branch cost more than the extra arithmetic.
inline void colour_table(const std::uint8_t* block, bool dxt1, std::uint32_t half,
                         std::uint32_t third, std::uint32_t out[4]) {
  const std::uint16_t c0 = detail::load_u16_le(block), c1 = detail::load_u16_le(block + 2);
  const Rgb a = widen_565(c0), b = widen_565(c1);
  out[0] = word(a.r, a.g, a.b, 255);
  out[1] = word(b.r, b.g, b.b, 255);
  const std::uint32_t four2 = word((2 * a.r + b.r + third) / 3, (2 * a.g + b.g + third) / 3,
                                   (2 * a.b + b.b + third) / 3, 255);
  const std::uint32_t four3 = word((a.r + 2 * b.r + third) / 3, (a.g + 2 * b.g + third) / 3,
                                   (a.b + 2 * b.b + third) / 3, 255);
  const std::uint32_t three2 =
      word((a.r + b.r + half) / 2, (a.g + b.g + half) / 2, (a.b + b.b + half) / 2, 255);
  const bool four = !dxt1 || c0 > c1;
  out[2] = four ? four2 : three2;
  out[3] = four ? four3 : 0u;  // three-colour mode: transparent black
}

}  // namespace aclight::assets
