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

int height_at(int gx, int gy, std::uint32_t seed) {
  double x = gx, y = gy;
  double h = 110.0 +
             70.0 * std::sin(x * 0.0061 + phase(seed, 1)) * std::cos(y * 0.0053 + phase(seed, 2)) +
             35.0 * std::sin((x + y) * 0.021 + phase(seed, 3)) +
             18.0 * std::sin(x * 0.067 + phase(seed, 4)) * std::sin(y * 0.059 + phase(seed, 5)) +
             6.0 * std::cos(x * 0.19 - y * 0.17 + phase(seed, 6));
  return std::clamp(static_cast<int>(std::lround(h)), 0, 255);
}

// Terrain type from height (ac-formats §4.3 type numbers: 16..20 are water).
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
  for (int x = 0; x < kLandblockSide; ++x) {
    for (int y = 0; y < kLandblockSide; ++y) {
      int gx = 8 * block_x + x, gy = 8 * block_y + y;
      int h = height_at(gx, gy, seed);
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
