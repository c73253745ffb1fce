// The split-diagonal hash of ConstructPolygons (CLandBlockStruct::ConstructPolygons,
// docs/terrain.md) and the land cell id.
#include "aclight/terrain.hpp"

namespace aclight {

std::uint32_t split_hash(std::uint32_t gx, std::uint32_t gy) {
  // int32 wrapping arithmetic is uint32 arithmetic mod 2^32: done unsigned to avoid UB.
  return gy * (214614067u * gx + 1813693831u) - 1109124029u * gx - 1369149221u;
}

bool sw_to_ne_cut(std::uint32_t gx, std::uint32_t gy) {
  // (double)h · 2^-32 >= 0.5 is exactly the top bit of h (CLandBlockStruct::ConstructPolygons,
  // docs/terrain.md).
  return (split_hash(gx, gy) >> 31) != 0;
}

std::uint32_t land_cell_id(std::uint32_t block_id, int i, int j) {
  const int gx = static_cast<int>((block_id >> 24) & 0xFF) * 8 + i;
  const int gy = static_cast<int>((block_id >> 16) & 0xFF) * 8 + j;
  if (gx < 0 || gy < 0 || gx >= 255 * 8 || gy >= 255 * 8) return 0;
  const auto ux = static_cast<std::uint32_t>(gx);
  const auto uy = static_cast<std::uint32_t>(gy);
  return ((32u * (ux & ~7u) | (uy >> 3)) << 16) | ((uy & 7u) + 8u * (ux & 7u) + 1u);
}

}  // namespace aclight
