// Static objects as retail places them (docs/gpu.md "Objects"): a LandBlockInfo's objects and
// buildings, each a Setup (parts at their placement frames) or a bare GfxObj (a one-part
// Setup, CSetup::makeSimpleSetup), turned into parts with world frames. The renderer draws the
// parts' meshes.
#pragma once

#include <cstdint>
#include <vector>

#include "aclight/asset_geometry.hpp"
#include "aclight/export.hpp"
#include "aclight/landblock_info.hpp"
#include "aclight/result.hpp"

namespace aclight {

class AssetCache;  // aclight/asset_cache.hpp

// One GfxObj to draw: its frame (world or scene coordinates, as the caller's frame was) and its
// mesh scale in part space.
struct ScenePart {
  std::uint32_t gfx_id = 0;
  Frame frame;
  Vec3 scale{1.0f, 1.0f, 1.0f};
  friend bool operator==(const ScenePart&, const ScenePart&) = default;
};

// The parts of object `id` placed at `frame`: a GfxObj (0x01) is one part at the frame; a Setup
// (0x02) gives its parts at the default placement (CPartArray::SetPlacementFrame(0x65), see
// place_parts). Parts whose GfxObj id is 0 are left out. Errors: another id range, or the Setup
// failing to load (the error names the id).
ACLIGHT_API Result<std::vector<ScenePart>> object_parts(const AssetCache& assets, std::uint32_t id,
                                                        const Frame& frame);

// Every object and building of a LandBlockInfo (objects first, then buildings, in record order)
// with world frames: the landblock's SW corner (192·XX, 192·YY, 0) plus the record's frame
// (LandBlockInfo frames are in landblock coordinates; z is absolute).
ACLIGHT_API Result<std::vector<ScenePart>> landblock_parts(const AssetCache& assets,
                                                           const LandBlockInfo& info);

}  // namespace aclight
