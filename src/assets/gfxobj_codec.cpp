// GfxObj record (CGfxObj::Serialize; docs/assets.md "GfxObj"): id, flags, compressed surface
// count and surfaces, the vertex array, the physics block (flag 0x1), the sort centre, the
// drawing block (flag 0x2) and the degrade id (flag 0x8). No alignment anywhere.
#include "aclight/gfxobj.hpp"
#include "assets/asset_bytes.hpp"
#include "assets/geometry_codec.hpp"

namespace aclight {

using detail::ByteReader;
using detail::ByteWriter;

Result<GfxObj> decode_gfxobj(std::span<const std::uint8_t> record) {
  ByteReader r(record, "gfxobj");
  GfxObj g;
  g.id = r.u32("id");
  g.flags = r.u32("flags");
  const std::uint32_t ns = detail::compressed_count(r, "surfaces", 4);
  g.surfaces.resize(ns);
  for (std::uint32_t& s : g.surfaces) s = r.u32("surfaces");
  detail::read_vertex_array(r, g.vertices);
  if (!r.failed() && (g.flags & kGfxObjHasPhysics)) {
    const std::uint32_t n =
        detail::compressed_count(r, "physics_polygons", detail::kMinPolygonSize);
    // Physics polygons are never drawn; their surface fields are usually -1 and not checked.
    detail::read_polygons(r, n, g.physics_polygons, g.vertices.size(), false, 0);
    if (!r.failed())
      detail::read_bsp(r, BspTreeType::kPhysics, g.physics_polygons.size(), g.physics_bsp);
  }
  g.sort_center = detail::read_vec3(r, "sort_center");
  if (!r.failed() && (g.flags & kGfxObjHasDrawing)) {
    const std::uint32_t n = detail::compressed_count(r, "polygons", detail::kMinPolygonSize);
    detail::read_polygons(r, n, g.polygons, g.vertices.size(), true, g.surfaces.size());
    if (!r.failed()) detail::read_bsp(r, BspTreeType::kDrawing, g.polygons.size(), g.drawing_bsp);
  }
  if (!r.failed() && (g.flags & kGfxObjHasDegrade)) g.degrade_id = r.u32("did_degrade");
  ACLIGHT_TRY(detail::finish(r));
  return g;
}

std::vector<std::uint8_t> encode_gfxobj(const GfxObj& g) {
  const bool physics = !g.physics_bsp.empty();
  const bool drawing = !g.drawing_bsp.empty();
  ACLIGHT_CHECK(physics || g.physics_polygons.empty(), "physics polygons need a physics BSP");
  ACLIGHT_CHECK(drawing || g.polygons.empty(), "drawing polygons need a drawing BSP");
  std::uint32_t flags = g.flags & ~(kGfxObjHasPhysics | kGfxObjHasDrawing | kGfxObjHasDegrade);
  if (physics) flags |= kGfxObjHasPhysics;
  if (drawing) flags |= kGfxObjHasDrawing;
  if (g.degrade_id) flags |= kGfxObjHasDegrade;

  ByteWriter w;
  w.u32(g.id);
  w.u32(flags);
  detail::write_compressed_u32(w, static_cast<std::uint32_t>(g.surfaces.size()));
  for (std::uint32_t s : g.surfaces) w.u32(s);
  detail::write_vertex_array(w, g.vertices);
  if (physics) {
    detail::write_compressed_u32(w, static_cast<std::uint32_t>(g.physics_polygons.size()));
    for (const Polygon& p : g.physics_polygons) detail::write_polygon(w, p);
    detail::write_bsp(w, g.physics_bsp, BspTreeType::kPhysics, g.physics_polygons.size());
  }
  detail::write_vec3(w, g.sort_center);
  if (drawing) {
    detail::write_compressed_u32(w, static_cast<std::uint32_t>(g.polygons.size()));
    for (const Polygon& p : g.polygons) detail::write_polygon(w, p);
    detail::write_bsp(w, g.drawing_bsp, BspTreeType::kDrawing, g.polygons.size());
  }
  if (g.degrade_id) w.u32(*g.degrade_id);
  return std::move(w.bytes());
}

}  // namespace aclight
