// Which record an id names. Portal ids carry their type in the top byte (0x01 GfxObj, 0x02 Setup,
// ...); cell-dat ids carry it in the low 16 bits (0xFFFF landblock, 0xFFFE LandBlockInfo,
// 0x0100-0xFFFD EnvCell). The same number means different things in the two dats, so the dat's
// kind decides (the header's data set: 2 = cell, anything else is read as portal). The names are
// the ones `aclight show --json` prints as "type" and `aclight ls --type` takes (docs/assets.md).
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

#include "aclight/export.hpp"

namespace aclight {

enum class AssetType : std::uint8_t {
  kUnknown,
  kGfxObj,          // 0x01000000-0x0100FFFF
  kSetup,           // 0x02000000-0x0200FFFF
  kPalette,         // 0x04000000-0x0400FFFF
  kSurfaceTexture,  // 0x05000000-0x05FFFFFF
  kRenderSurface,   // 0x06000000-0x07FFFFFF
  kSurface,         // 0x08000000-0x0800FFFF
  kEnvironment,     // 0x0D000000-0x0D00FFFF
  kGfxObjDegrade,   // 0x11000000-0x1100FFFF
  kRegion,          // 0x13000000-0x1300FFFF
  kLandblock,       // cell dat 0xXXYYFFFF
  kLandblockInfo,   // cell dat 0xXXYYFFFE
  kEnvCell,         // cell dat 0xXXYY0100-0xXXYYFFFD
};

enum class DatKind : std::uint8_t { kPortal, kCell };

// The dat kind from a header's data set (1 portal, 2 cell, 3 local; local and unknown read as
// portal, whose id ranges they share).
ACLIGHT_API DatKind dat_kind_of_data_set(std::uint32_t data_set);

// kUnknown for an id no supported range holds (e.g. 0x03 animations, cell numbers 0x0001-0x00FF).
ACLIGHT_API AssetType asset_type_of(std::uint32_t id, DatKind dat);

// "gfxobj", "setup", "palette", "surface_texture", "render_surface", "surface", "environment",
// "gfxobj_degrade", "region", "landblock", "landblock_info", "env_cell"; "unknown".
ACLIGHT_API const char* asset_type_name(AssetType type);
ACLIGHT_API std::optional<AssetType> asset_type_from_name(std::string_view name);

}  // namespace aclight
