// GfxObj (portal dat 0x01000000-0x0100FFFF), a mesh: surfaces, one vertex array, physics
// polygons with their BSP, drawing polygons with theirs, and an optional LOD list id; and
// GfxObjDegradeInfo (0x11000000-0x1100FFFF), that LOD list (CGfxObj::Serialize,
// GfxObjDegradeInfo::UnPack; docs/assets.md "GfxObj"). Polygons, triangulation and BSP types come
// from polygon.hpp and bsp.hpp.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "aclight/asset_geometry.hpp"
#include "aclight/bsp.hpp"
#include "aclight/export.hpp"
#include "aclight/polygon.hpp"
#include "aclight/result.hpp"

namespace aclight {

inline constexpr std::uint32_t kGfxObjHasPhysics = 0x1;
inline constexpr std::uint32_t kGfxObjHasDrawing = 0x2;
inline constexpr std::uint32_t kGfxObjHasDegrade = 0x8;

// The encoder derives bits 0x1, 0x2 and 0x8 of `flags` from the content (a physics tree, a drawing
// tree, a degrade id) and keeps every other bit (0x4 is never tested by retail) as it is.
struct GfxObj {
  std::uint32_t id = 0;
  std::uint32_t flags = 0;
  std::vector<std::uint32_t> surfaces;  // Surface DIDs (0x08xxxxxx); 0 = none
  std::vector<Vertex> vertices;         // shared by physics and drawing polygons
  std::vector<Polygon> physics_polygons;
  BspTree physics_bsp;  // empty = no physics block
  Vec3 sort_center;
  std::vector<Polygon> polygons;            // drawing polygons
  BspTree drawing_bsp;                      // empty = no drawing block
  std::optional<std::uint32_t> degrade_id;  // GfxObjDegradeInfo DID (0x11xxxxxx)
  friend bool operator==(const GfxObj&, const GfxObj&) = default;
};

// Decodes a GfxObj record. Errors (truncation, a count the remaining bytes cannot hold, a vertex
// id or drawing-polygon surface index out of range, a BSP polygon reference out of range, a BSP
// deeper than kMaxBspDepth, bytes after the record, a non-canonical compressed count) name the
// record id and the byte offset.
ACLIGHT_API Result<GfxObj> decode_gfxobj(std::span<const std::uint8_t> record);
// The record bytes; encode_gfxobj(decode_gfxobj(x)) == x. The object must be well formed (UV
// index arrays sized as has_pos_uvs()/has_neg_uvs() say, at most 255 corners, polygons only with
// a tree, valid trees): a violation stops the program.
ACLIGHT_API std::vector<std::uint8_t> encode_gfxobj(const GfxObj& gfxobj);

// The drawing polygons as triangles (triangulate() over vertices, polygons and surfaces).
ACLIGHT_API TriangleMesh triangulate(const GfxObj& gfxobj, const TriangulateOptions& options = {});

// One level of detail (GfxObjInfo, 20 bytes).
struct GfxObjDegrade {
  std::uint32_t gfxobj_id = 0;
  std::uint32_t degrade_mode = 0;
  float min_dist = 0.0f;
  float ideal_dist = 0.0f;
  float max_dist = 0.0f;
  friend bool operator==(const GfxObjDegrade&, const GfxObjDegrade&) = default;
};

struct GfxObjDegradeInfo {
  std::uint32_t id = 0;
  std::vector<GfxObjDegrade> degrades;  // degrades[0] is the most detailed
  friend bool operator==(const GfxObjDegradeInfo&, const GfxObjDegradeInfo&) = default;
};

ACLIGHT_API Result<GfxObjDegradeInfo> decode_gfxobj_degrade(std::span<const std::uint8_t> record);
ACLIGHT_API std::vector<std::uint8_t> encode_gfxobj_degrade(const GfxObjDegradeInfo& info);

}  // namespace aclight
