// One record's check (docs/check.md "What is checked"): the decoder the id range names
// (asset_type_of), then the encoder on what it decoded, compared byte for byte with the record;
// RenderSurfaces and Surfaces also go through their pixels (texture_check.cpp).
#include "check/record_check.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include "aclight/env_cell.hpp"
#include "aclight/environment.hpp"
#include "aclight/gfxobj.hpp"
#include "aclight/landblock.hpp"
#include "aclight/landblock_info.hpp"
#include "aclight/palette.hpp"
#include "aclight/record_id.hpp"
#include "aclight/region.hpp"
#include "aclight/setup.hpp"

namespace aclight::check {

namespace {

// The first byte where `again` and `bytes` differ (the shorter length when one is a prefix of the
// other), or nullopt when they are equal.
std::optional<std::size_t> first_difference(std::span<const std::uint8_t> bytes,
                                            const std::vector<std::uint8_t>& again) {
  const std::size_t n = std::min(bytes.size(), again.size());
  const auto mis =
      std::mismatch(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(n), again.begin());
  const auto at = static_cast<std::size_t>(mis.first - bytes.begin());
  if (at < n) return at;
  if (bytes.size() != again.size()) return n;
  return std::nullopt;
}

// Decodes, records a decode failure, and compares the re-encoded bytes; the decoded value for
// the texture steps that follow.
template <class T, class Encode>
std::optional<T> decode_and_round_trip(std::uint32_t id, AssetType type,
                                       std::span<const std::uint8_t> bytes, Result<T> decoded,
                                       Encode encode, RecordOutcome& out) {
  if (!decoded) {
    out.failure = make_issue(id, type, DatCheckStage::kDecode, decoded.error());
    return std::nullopt;
  }
  const std::vector<std::uint8_t> again = encode(*decoded);
  if (const auto at = first_difference(bytes, again)) {
    Error e{ErrorCode::kBadValue,
            std::string(asset_type_name(type)) + " record " + format_record_id(id) +
                ": re-encoding gives " + std::to_string(again.size()) + " bytes for the " +
                std::to_string(bytes.size()) + " read; they first differ at byte offset " +
                std::to_string(*at)};
    out.mismatch = make_issue(id, type, DatCheckStage::kRoundTrip, e, *at);
  } else {
    out.round_trip = true;
  }
  return std::move(decoded).value();
}

}  // namespace

RecordOutcome check_record(std::uint32_t id, AssetType type, std::span<const std::uint8_t> bytes,
                           const RecordReader& read) {
  RecordOutcome out;
  auto codec = [&](auto decoded, auto encode) {
    return decode_and_round_trip(id, type, bytes, std::move(decoded), encode, out);
  };
  switch (type) {
    case AssetType::kGfxObj:
      codec(decode_gfxobj(bytes), [](const GfxObj& v) { return encode_gfxobj(v); });
      break;
    case AssetType::kSetup:
      codec(decode_setup(bytes), [](const Setup& v) { return encode_setup(v); });
      break;
    case AssetType::kPalette:
      codec(decode_palette(bytes), [](const Palette& v) { return encode_palette(v); });
      break;
    case AssetType::kSurfaceTexture:
      codec(decode_surface_texture(bytes),
            [](const SurfaceTexture& v) { return encode_surface_texture(v); });
      break;
    case AssetType::kRenderSurface: {
      const auto rs = codec(decode_render_surface(bytes),
                            [](const RenderSurface& v) { return encode_render_surface(v); });
      if (rs) check_render_surface_pixels(id, *rs, read, out);
      break;
    }
    case AssetType::kSurface: {
      const auto s =
          codec(decode_surface(bytes, id), [](const Surface& v) { return encode_surface(v); });
      if (s) check_surface_texture_chain(id, *s, read, out);
      break;
    }
    case AssetType::kEnvironment:
      codec(decode_environment(bytes), [](const Environment& v) { return encode_environment(v); });
      break;
    case AssetType::kGfxObjDegrade:
      codec(decode_gfxobj_degrade(bytes),
            [](const GfxObjDegradeInfo& v) { return encode_gfxobj_degrade(v); });
      break;
    case AssetType::kRegion:
      codec(decode_region(bytes), [](const Region& v) { return encode_region(v); });
      break;
    case AssetType::kLandblock:
      codec(decode_landblock(bytes), [](const Landblock& v) { return encode_landblock(v); });
      break;
    case AssetType::kLandblockInfo:
      codec(decode_landblock_info(bytes),
            [](const LandBlockInfo& v) { return encode_landblock_info(v); });
      break;
    case AssetType::kEnvCell:
      codec(decode_env_cell(bytes), [](const EnvCell& v) { return encode_env_cell(v); });
      break;
    case AssetType::kUnknown:
      break;  // no codec: reading its bytes through the container was the whole check
  }
  out.decoded = !out.failure;
  if (!out.decoded) out.round_trip = false;
  return out;
}

}  // namespace aclight::check
