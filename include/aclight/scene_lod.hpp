// The landscape LOD window of retail (LScape, docs/gpu.md "Terrain LOD"): the mid_width² = 11 × 11
// landblocks around the viewer's block, each generated at the poly size and seam direction
// LScape::get_block_orient gives it (Chebyshev distance 0–1: 1, 2: 2, 3–4: 4, 5: 8).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "aclight/export.hpp"
#include "aclight/terrain.hpp"

namespace aclight {

inline constexpr int kLodMidRadius = 5;  // LScape::mid_radius (mid_width = 11)

enum class LodMode : std::uint8_t {
  kRetail,  // the retail window and rings around the viewer's block
  kFull,    // every block at poly size 1 (as the viewer block), no window: NON-RETAIL
};

struct LodBlock {
  int block_x = 0, block_y = 0;
  BlockOrient orient;
  friend bool operator==(const LodBlock&, const LodBlock&) = default;
};

// The blocks (vx + dx, vy + dy), |dx|, |dy| ≤ 5, that lie on the 255 × 255 grid, x-major
// (dx outer, dy inner), each with block_orient(dx, dy).
ACLIGHT_API std::vector<LodBlock> lod_window(int viewer_block_x, int viewer_block_y);

// What block (bx, by) is generated at for a viewer in block (vx, vy): block_orient of the offset
// under kRetail (nullopt outside the window: retail has it unloaded), poly size 1 and no seam
// direction under kFull.
ACLIGHT_API std::optional<BlockOrient> lod_orient(LodMode mode, int viewer_block_x,
                                                  int viewer_block_y, int block_x, int block_y);

}  // namespace aclight
