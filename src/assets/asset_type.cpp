// Id ranges of the record types (DBObj type dispatch on the id's top byte in the portal dat and on
// its low 16 bits in the cell dat); docs/assets.md lists them.
#include "aclight/asset_type.hpp"

#include <array>
#include <utility>

namespace aclight {

namespace {

constexpr std::array<std::pair<AssetType, const char*>, 12> kNames{{
    {AssetType::kGfxObj, "gfxobj"},
    {AssetType::kSetup, "setup"},
    {AssetType::kPalette, "palette"},
    {AssetType::kSurfaceTexture, "surface_texture"},
    {AssetType::kRenderSurface, "render_surface"},
    {AssetType::kSurface, "surface"},
    {AssetType::kEnvironment, "environment"},
    {AssetType::kGfxObjDegrade, "gfxobj_degrade"},
    {AssetType::kRegion, "region"},
    {AssetType::kLandblock, "landblock"},
    {AssetType::kLandblockInfo, "landblock_info"},
    {AssetType::kEnvCell, "env_cell"},
}};

}  // namespace

DatKind dat_kind_of_data_set(std::uint32_t data_set) {
  return data_set == 2 ? DatKind::kCell : DatKind::kPortal;
}

AssetType asset_type_of(std::uint32_t id, DatKind dat) {
  if (dat == DatKind::kCell) {
    const std::uint32_t low = id & 0xFFFFu;
    if (low == 0xFFFFu) return AssetType::kLandblock;
    if (low == 0xFFFEu) return AssetType::kLandblockInfo;
    if (low >= 0x0100u) return AssetType::kEnvCell;
    return AssetType::kUnknown;
  }
  const std::uint32_t top = id >> 24;
  const bool low16 = (id & 0x00FF0000u) == 0;  // types whose range is 0xTT000000-0xTT00FFFF
  switch (top) {
    case 0x01:
      return low16 ? AssetType::kGfxObj : AssetType::kUnknown;
    case 0x02:
      return low16 ? AssetType::kSetup : AssetType::kUnknown;
    case 0x04:
      return low16 ? AssetType::kPalette : AssetType::kUnknown;
    case 0x05:
      return AssetType::kSurfaceTexture;
    case 0x06:
    case 0x07:
      return AssetType::kRenderSurface;
    case 0x08:
      return low16 ? AssetType::kSurface : AssetType::kUnknown;
    case 0x0D:
      return low16 ? AssetType::kEnvironment : AssetType::kUnknown;
    case 0x11:
      return low16 ? AssetType::kGfxObjDegrade : AssetType::kUnknown;
    case 0x13:
      return low16 ? AssetType::kRegion : AssetType::kUnknown;
    default:
      return AssetType::kUnknown;
  }
}

const char* asset_type_name(AssetType type) {
  for (const auto& [t, name] : kNames)
    if (t == type) return name;
  return "unknown";
}

std::optional<AssetType> asset_type_from_name(std::string_view name) {
  for (const auto& [t, n] : kNames)
    if (name == n) return t;
  return std::nullopt;
}

}  // namespace aclight
