// CLandBlockStruct::TransAdjust (docs/terrain.md): seam stitching of 4×4 and 2×2
// blocks against the neighbouring LOD rings.
#include <algorithm>

#include "terrain/terrain_internal.hpp"

namespace aclight::detail {

namespace {

// (z_a + z_b)·0.5 in double, stored as float (CLandBlockStruct::TransAdjust, docs/terrain.md).
float avg(float a, float b) {
  return static_cast<float>((static_cast<double>(a) + b) * 0.5);
}

}  // namespace

void trans_adjust(TerrainBlock& out, const Landblock& block,
                  std::span<const float, 256> height_table, BlockDirection dir) {
  const int spc = out.side_cell_count;
  auto z = [&](int x, int y) -> float& { return out.positions[out.vertex_index(x, y)].z; };
  using D = BlockDirection;
  const bool north = dir == D::kNorth || dir == D::kNorthWest || dir == D::kNorthEast;
  const bool west = dir == D::kWest || dir == D::kNorthWest || dir == D::kSouthWest;
  const bool south = dir == D::kSouth || dir == D::kSouthWest || dir == D::kSouthEast;
  const bool east = dir == D::kEast || dir == D::kNorthEast || dir == D::kSouthEast;
  // Item 1: average the odd vertices on the edge(s) facing the coarser outer ring. The
  // corners (even indices) are never touched, so the edge order does not matter.
  for (int k = 1; k < spc; k += 2) {
    if (north) z(k, spc) = avg(z(k - 1, spc), z(k + 1, spc));
    if (west) z(0, k) = avg(z(0, k - 1), z(0, k + 1));
    if (south) z(k, 0) = avg(z(k - 1, 0), z(k + 1, 0));
    if (east) z(spc, k) = avg(z(spc, k - 1), z(spc, k + 1));
  }
  // Item 2: 4×4 blocks, pure directions only: on the inner edge (facing the finer ring) lower
  // each odd coarse vertex to the linear extrapolations of the full-resolution samples beside
  // it. H(k) reads the table at the k-th full-resolution sample along that edge.
  if (spc != 4 || !(dir == D::kNorth || dir == D::kSouth || dir == D::kEast || dir == D::kWest)) {
    return;
  }
  auto sample_index = [&](int k) {
    switch (dir) {
      case D::kNorth:
        return 9 * k;  // the south edge y = 0
      case D::kSouth:
        return 9 * k + 8;  // the north edge y = 8
      case D::kEast:
        return k;  // the west edge x = 0
      default:
        return 72 + k;  // kWest: the east edge x = 8
    }
  };
  auto H = [&](int k) { return static_cast<double>(height_table[block.height[sample_index(k)]]); };
  for (int odd = 1; odd < spc; odd += 2) {
    const int p = 2 * odd;  // 2 or 6
    float* target = nullptr;
    switch (dir) {
      case D::kNorth:
        target = &z(odd, 0);
        break;
      case D::kSouth:
        target = &z(odd, spc);
        break;
      case D::kEast:
        target = &z(0, odd);
        break;
      default:
        target = &z(spc, odd);
        break;
    }
    const double lo = 2.0 * H(p - 1) - H(p - 2);
    const double hi = 2.0 * H(p + 1) - H(p + 2);
    *target = static_cast<float>(std::min({static_cast<double>(*target), lo, hi}));
  }
}

}  // namespace aclight::detail
