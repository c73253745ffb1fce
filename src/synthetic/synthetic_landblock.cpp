// Synthetic landblocks (see aclight/synthetic.hpp). Heights are one smooth function of the global
// vertex position (gx, gy) = (8·block_x + x, 8·block_y + y), so shared edges agree exactly.
#include <algorithm>
#include <cmath>

#include "aclight/synthetic.hpp"

namespace aclight {

namespace {

std::uint32_t mix(std::uint32_t x) {
  x ^= x >> 16;
  x *= 0x7FEB352Du;
  x ^= x >> 15;
  x *= 0x846CA68Bu;
  x ^= x >> 16;
  return x;
}

double phase(std::uint32_t seed, std::uint32_t k) {
  return static_cast<double>(mix(seed * 0x9E3779B9u + k) % 6283u) / 1000.0;
}

// The height field, h(gx, gy) =
//   110 + 70·sin(0.0061·x + p1)·cos(0.0053·y + p2) + 35·sin(0.021·(x + y) + p3)
//       + 18·sin(0.067·x + p4)·sin(0.059·y + p5) + 6·cos(0.19·x − 0.17·y + p6),
// rounded and clamped to 0..255. The terms that depend on x only, y only or x + y only are
// evaluated once per block row, column or diagonal (the same doubles as per vertex: the
// expressions and their inputs are unchanged), so a block costs 134 trig calls, not 567.
class HeightField {
 public:
  HeightField(int block_x, int block_y, std::uint32_t seed) : gx0_(8 * block_x), gy0_(8 * block_y) {
    for (int k = 0; k < 6; ++k) p_[k] = phase(seed, static_cast<std::uint32_t>(k + 1));
    for (int i = 0; i < kLandblockSide; ++i) {
      const double x = gx0_ + i, y = gy0_ + i;
      sin_x1_[i] = std::sin(x * 0.0061 + p_[0]);
      cos_y2_[i] = std::cos(y * 0.0053 + p_[1]);
      sin_x4_[i] = std::sin(x * 0.067 + p_[3]);
      sin_y5_[i] = std::sin(y * 0.059 + p_[4]);
    }
    for (int d = 0; d < 2 * kLandblockSide - 1; ++d) {
      const double x_plus_y = static_cast<double>(gx0_ + gy0_ + d);
      sin_xy3_[d] = std::sin(x_plus_y * 0.021 + p_[2]);
    }
  }

  // (x, y): the vertex within the block.
  int at(int x, int y) const {
    const double gx = gx0_ + x, gy = gy0_ + y;
    const double h = 110.0 + 70.0 * sin_x1_[x] * cos_y2_[y] + 35.0 * sin_xy3_[x + y] +
                     18.0 * sin_x4_[x] * sin_y5_[y] + 6.0 * std::cos(gx * 0.19 - gy * 0.17 + p_[5]);
    return std::clamp(static_cast<int>(std::lround(h)), 0, 255);
  }

 private:
  int gx0_, gy0_;
  double p_[6];
  double sin_x1_[kLandblockSide], cos_y2_[kLandblockSide];
  double sin_x4_[kLandblockSide], sin_y5_[kLandblockSide];
  double sin_xy3_[2 * kLandblockSide - 1];
};

// Terrain type from height (docs/terrain.md type numbers: 16..20 are water).
int type_for(int h) {
  if (h < 55) return 20;   // deep sea
  if (h < 70) return 18;   // shallow sea
  if (h < 80) return 10;   // yellow sand
  if (h < 140) return 1;   // grassland
  if (h < 175) return 3;   // lush grass
  if (h < 205) return 14;  // semi-barren rock
  if (h < 230) return 0;   // barren rock
  return 15;               // snow
}

}  // namespace

Landblock synthetic_landblock(int block_x, int block_y, std::uint32_t seed) {
  Landblock b;
  b.id = landblock_id(block_x, block_y);
  b.has_objects = 0;
  const HeightField field(block_x, block_y, seed);
  for (int x = 0; x < kLandblockSide; ++x) {
    for (int y = 0; y < kLandblockSide; ++y) {
      int gx = 8 * block_x + x, gy = 8 * block_y + y;
      int h = field.at(x, y);
      int type = type_for(h);
      bool water = type >= 16 && type <= 20;
      int road = (!water && (gx % 96 == 0 || gy % 96 == 0)) ? 1 : 0;
      int scenery = water ? 0
                          : static_cast<int>(mix(seed ^ (static_cast<std::uint32_t>(gx) * 4099u +
                                                         static_cast<std::uint32_t>(gy))) %
                                             32u);
      int i = Landblock::index(x, y);
      b.terrain[i] = static_cast<std::uint16_t>((scenery << 11) | (type << 2) | road);
      b.height[i] = static_cast<std::uint8_t>(h);
    }
  }
  return b;
}

}  // namespace aclight
