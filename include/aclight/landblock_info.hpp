// LandBlockInfo (cell dat 0xXXYYFFFE): a landblock's interior cell count, outdoor static
// objects, buildings with their portals into EnvCells, and the access restriction table
// (CLandBlockInfo::UnPack, CBldPortal::UnPack; docs/assets.md "LandBlockInfo").
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "aclight/asset_geometry.hpp"
#include "aclight/export.hpp"
#include "aclight/result.hpp"

namespace aclight {

inline constexpr std::uint16_t kLandBlockInfoHasRestrictions = 0x1;  // pack_mask bit

// CBldPortal: 8 bytes + 2 per stab, padded with 2 zero bytes when the stab count is odd.
struct BuildingPortal {
  std::uint16_t flags = 0;  // 0x1 exact match, 0x2 portal_side false (as CellPortal)
  std::uint16_t other_cell_id = 0;
  std::uint16_t other_portal_id = 0;
  std::vector<std::uint16_t> stab_list;  // EnvCell numbers visible through the portal
  friend bool operator==(const BuildingPortal&, const BuildingPortal&) = default;
};

struct BuildInfo {
  std::uint32_t model_id = 0;  // GfxObj or Setup of the building shell
  Frame frame;                 // landblock coordinates
  std::uint32_t num_leaves = 0;
  std::vector<BuildingPortal> portals;
  friend bool operator==(const BuildInfo&, const BuildInfo&) = default;
};

struct RestrictionEntry {
  std::uint32_t key = 0;    // a cell id
  std::uint32_t value = 0;  // IID of the object controlling access
  friend bool operator==(const RestrictionEntry&, const RestrictionEntry&) = default;
};

// The encoder writes the restriction table when pack_mask has bit 0x1 or the table is not empty
// (setting the bit); other pack_mask bits are kept. Entries keep their order (retail writes them
// bucket by bucket) and the bucket count is kept.
struct LandBlockInfo {
  std::uint32_t id = 0;
  std::uint32_t num_cells = 0;  // EnvCells 0xXXYY0100 .. 0xXXYY0100 + num_cells - 1
  std::vector<StaticObject> objects;
  std::uint16_t pack_mask = 0;
  std::vector<BuildInfo> buildings;
  std::uint16_t restriction_bucket_count = 8;
  std::vector<RestrictionEntry> restrictions;
  friend bool operator==(const LandBlockInfo&, const LandBlockInfo&) = default;
};

// Errors (truncation, counts the bytes cannot hold, non-zero pad bytes, bytes after the record)
// name the record id and the byte offset.
ACLIGHT_API Result<LandBlockInfo> decode_landblock_info(std::span<const std::uint8_t> record);
// encode_landblock_info(decode_landblock_info(x)) == x; at most 65535 buildings, stabs per
// portal and restrictions (else the program stops).
ACLIGHT_API std::vector<std::uint8_t> encode_landblock_info(const LandBlockInfo& info);

}  // namespace aclight
