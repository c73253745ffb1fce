// LScape's view window and its LOD rings (LScape::get_block_orient over the mid_width² grid;
// docs/gpu.md "Terrain LOD").
#include <algorithm>
#include <cstdlib>

#include "aclight/scene_lod.hpp"

namespace aclight {

namespace {

constexpr int kGrid = 255;  // LandDefs: 255 × 255 landblocks

}  // namespace

std::vector<LodBlock> lod_window(int vx, int vy) {
  std::vector<LodBlock> out;
  out.reserve((2 * kLodMidRadius + 1) * (2 * kLodMidRadius + 1));
  for (int dx = -kLodMidRadius; dx <= kLodMidRadius; ++dx) {
    for (int dy = -kLodMidRadius; dy <= kLodMidRadius; ++dy) {
      const int bx = vx + dx, by = vy + dy;
      if (bx < 0 || by < 0 || bx >= kGrid || by >= kGrid) continue;
      out.push_back(LodBlock{bx, by, block_orient(dx, dy)});
    }
  }
  return out;
}

std::optional<BlockOrient> lod_orient(LodMode mode, int vx, int vy, int bx, int by) {
  if (mode == LodMode::kFull) return BlockOrient{};
  const int dx = bx - vx, dy = by - vy;
  if (std::max(std::abs(dx), std::abs(dy)) > kLodMidRadius) return std::nullopt;
  return block_orient(dx, dy);
}

}  // namespace aclight
