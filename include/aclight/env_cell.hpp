// EnvCell (cell dat 0xXXYY0100-0xXXYYFFFD): an interior cell, which cell struct of which
// Environment it uses, where it sits in the landblock, its portals to neighbour cells, the cells
// visible from it and its static objects (CEnvCell::UnPack, CCellPortal::UnPack;
// docs/assets.md "EnvCell").
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "aclight/asset_geometry.hpp"
#include "aclight/export.hpp"
#include "aclight/result.hpp"

namespace aclight {

inline constexpr std::uint32_t kEnvCellSeenOutside = 0x1;
inline constexpr std::uint32_t kEnvCellHasStaticObjects = 0x2;
inline constexpr std::uint32_t kEnvCellHasRestrictionObject = 0x8;

inline constexpr std::uint16_t kPortalExactMatch = 0x1;
inline constexpr std::uint16_t kPortalSideNegative = 0x2;  // retail: portal_side = !(flags & 2)
inline constexpr std::uint16_t kPortalOtherOutside = 0x4;  // other side is outdoors

// CCellPortal (8 bytes).
struct CellPortal {
  std::uint16_t flags = 0;
  std::uint16_t polygon_id = 0;       // portal polygon of the cell struct
  std::uint16_t other_cell_id = 0;    // cell number; retail writes 0xFFFF when outside
  std::uint16_t other_portal_id = 0;  // portal index in the other cell

  bool exact_match() const { return (flags & kPortalExactMatch) != 0; }
  bool portal_side() const { return (flags & kPortalSideNegative) == 0; }
  bool other_is_outside() const { return (flags & kPortalOtherOutside) != 0; }
  friend bool operator==(const CellPortal&, const CellPortal&) = default;
};

// The encoder writes the static-object list when flags has 0x2 or the list is not empty, and
// restriction_obj when flags has 0x8 or it is not 0 (setting the bits); 0x1 is kept.
struct EnvCell {
  std::uint32_t id = 0;
  std::uint32_t flags = 0;
  std::uint32_t cell_id = 0;            // the cell's own DID again (landblock mask source)
  std::vector<std::uint16_t> surfaces;  // Surface DID = value | 0x08000000
  std::uint16_t environment_id = 0;     // Environment DID = value | 0x0D000000
  std::uint16_t cell_struct = 0;        // index into the Environment's cell structs
  Frame position;                       // cell-local -> landblock coordinates
  std::vector<CellPortal> portals;
  std::vector<std::uint16_t> visible_cells;  // cell numbers in this landblock
  std::vector<StaticObject> static_objects;  // frames in landblock coordinates
  std::uint32_t restriction_obj = 0;

  std::uint32_t surface_did(std::size_t i) const { return 0x08000000u | surfaces[i]; }
  std::uint32_t environment_did() const { return 0x0D000000u | environment_id; }
  std::uint32_t landblock_mask() const { return cell_id & 0xFFFF0000u; }
  std::uint32_t cell_did(std::uint16_t number) const { return landblock_mask() | number; }
  bool seen_outside() const { return (flags & kEnvCellSeenOutside) != 0; }
  friend bool operator==(const EnvCell&, const EnvCell&) = default;
};

// Errors (truncation, counts the bytes cannot hold, bytes after the record) name the record id
// and the byte offset.
ACLIGHT_API Result<EnvCell> decode_env_cell(std::span<const std::uint8_t> record);
// encode_env_cell(decode_env_cell(x)) == x; at most 255 surfaces and portals and 65535 visible
// cells (else the program stops).
ACLIGHT_API std::vector<std::uint8_t> encode_env_cell(const EnvCell& cell);

}  // namespace aclight
