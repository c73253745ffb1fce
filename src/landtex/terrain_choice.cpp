// Which layers a cell's texture has and which alpha maps they use (docs/terrain-texture.md
// "Layers", "Roads", "Alpha-map choice"): TexMerge::GetTerrain, GetRoadCode, GetTerrainTex,
// FindTerrainAlpha and FindRoadAlpha.
#include <string>

#include "aclight/landtex.hpp"
#include "aclight/record_id.hpp"

namespace aclight {

namespace {

// The smallest r in 0..3 with rot^r(from) == to.
std::optional<std::uint32_t> rotation_between(std::uint32_t from, std::uint32_t to) {
  std::uint32_t c = from;
  for (std::uint32_t r = 0; r < 4; ++r) {
    if (c == to) return r;
    c = rotate_code(c);
  }
  return std::nullopt;
}

std::string hex(std::uint32_t v) {
  return format_record_id(v);
}

}  // namespace

TerrainLayers terrain_layers(std::uint32_t pcode) {
  const std::array<std::uint32_t, 4> t = pcode_fields(pcode).type;
  TerrainLayers out;
  // 1. The smallest i in 0..2 whose type recurs at a later corner.
  int repeated = -1;
  for (int i = 0; i < 3 && repeated < 0; ++i) {
    for (int j = i + 1; j < 4; ++j) {
      if (t[i] == t[j]) {
        repeated = i;
        break;
      }
    }
  }
  if (repeated < 0) {  // 2. four different types
    out.base = t[0];
    out.overlays = {{t[1], kCornerSE}, {t[2], kCornerNE}, {t[3], kCornerNW}};
    return out;
  }
  // 3. Walk the corners that are not the base type; at most two overlays.
  const std::uint32_t b = t[repeated];
  out.base = b;
  for (std::uint32_t k = 0; k < 4; ++k) {
    if (t[k] == b) continue;
    if (out.overlays.empty()) {
      out.overlays.push_back({t[k], 1u << k});
      continue;
    }
    TerrainOverlay& first = out.overlays[0];
    if (t[k] == first.terrain && first.code == (1u << (k - 1))) {
      first.code += 1u << k;  // two adjacent corners of one type: a side overlay
    } else {
      out.overlays.push_back({t[k], 1u << k});
    }
    break;
  }
  return out;
}

RoadLayers road_layers(std::uint32_t pcode) {
  const std::array<std::uint32_t, 4> r = pcode_fields(pcode).road;
  RoadLayers out;
  for (std::uint32_t k = 0; k < 4; ++k) {
    if (r[k] != 0) out.mask |= 1u << k;
  }
  switch (out.mask) {
    case 0x0:
      break;
    case 0xF:
      out.full_road = true;
      break;
    case 0xE:
      out.codes = {6, 12};
      break;
    case 0xD:
      out.codes = {9, 12};
      break;
    case 0xB:
      out.codes = {9, 3};
      break;
    case 0x7:
      out.codes = {3, 6};
      break;
    default:
      out.codes = {out.mask};
  }
  return out;
}

const TMTerrainDesc* terrain_tex(const TexMerge& merge, std::uint32_t terrain, bool* fallback) {
  if (fallback != nullptr) *fallback = false;
  for (const TMTerrainDesc& d : merge.terrain_desc) {
    if (d.terrain_type == terrain) return &d;
  }
  if (merge.terrain_desc.empty()) return nullptr;
  if (fallback != nullptr) *fallback = true;
  return &merge.terrain_desc[0];
}

Result<AlphaChoice> find_terrain_alpha(const TexMerge& merge, std::uint32_t pcode,
                                       std::uint32_t code) {
  const bool corner = code == 1 || code == 2 || code == 4 || code == 8;
  const std::vector<TerrainAlphaMap>& list =
      corner ? merge.corner_terrain_maps : merge.side_terrain_maps;
  const char* list_name = corner ? "corner_terrain_maps" : "side_terrain_maps";
  // Retail reads through a null list here; aclight fails the build.
  if (list.empty()) {
    return Error{ErrorCode::kNotFound, "pcode " + hex(pcode) + ": overlay code " +
                                           std::to_string(code) + " needs a map from " + list_name +
                                           ", which is empty"};
  }
  AlphaChoice c;
  c.side = !corner;
  c.index = alpha_index(pcode, static_cast<std::uint32_t>(list.size()));
  const TerrainAlphaMap& map = list[c.index];
  c.texture_id = map.texture_id;
  const std::optional<std::uint32_t> r = rotation_between(map.tcode, code);
  if (!r) {
    return Error{ErrorCode::kBadValue,
                 "pcode " + hex(pcode) + ": " + list_name + "[" + std::to_string(c.index) +
                     "] (alpha map " + hex(map.texture_id) + ", tcode " +
                     std::to_string(map.tcode) + ") cannot be rotated to overlay code " +
                     std::to_string(code)};
  }
  c.rotation = *r;
  return c;
}

std::optional<AlphaChoice> find_road_alpha(const TexMerge& merge, std::uint32_t pcode,
                                           std::uint32_t code) {
  const auto n = static_cast<std::uint32_t>(merge.road_maps.size());
  if (n == 0) return std::nullopt;
  const std::uint32_t start = alpha_index(pcode, n);
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t at = (start + i) % n;
    const RoadAlphaMap& map = merge.road_maps[at];
    if (const std::optional<std::uint32_t> r = rotation_between(map.rcode, code)) {
      return AlphaChoice{false, at, *r, map.texture_id};
    }
  }
  return std::nullopt;
}

CellTextureChoice choose_cell_texture(const TexMerge& merge, std::uint32_t pcode) {
  CellTextureChoice c;
  c.pcode = pcode;
  c.single_texture = single_texture(pcode);
  const RoadLayers roads = road_layers(pcode);
  c.full_road = roads.full_road;
  const TerrainLayers layers = terrain_layers(pcode);
  // FillTempTexBuffer: a full-road cell's base is the road texture when one exists.
  const bool road_tex = !merge.terrain_desc.empty();
  c.base = c.full_road && road_tex ? kRoadTerrainType : layers.base;
  if (c.full_road) return c;
  for (const TerrainOverlay& o : layers.overlays) {
    Result<AlphaChoice> a = find_terrain_alpha(merge, pcode, o.code);
    if (!a) {
      c.error = a.error();
      return c;
    }
    c.overlays.push_back({o, *a});
  }
  if (!road_tex) return c;
  for (std::uint32_t code : roads.codes) {
    if (std::optional<AlphaChoice> a = find_road_alpha(merge, pcode, code)) {
      c.roads.push_back({code, *a});
    } else {
      c.skipped_road_codes.push_back(code);
    }
  }
  return c;
}

}  // namespace aclight
