// CPolygon (CPolygon::UnPack, Pack; docs/assets.md "Shared structures"): 12 bytes, the vertex
// ids, then the UV index arrays whose presence the stippling bits and sides_type decide. No
// padding between polygons.
#include <string>

#include "assets/asset_bytes.hpp"
#include "assets/geometry_codec.hpp"

namespace aclight::detail {

namespace {

bool surface_ok(std::int16_t s, std::size_t num_surfaces) {
  return s == -1 || (s >= 0 && static_cast<std::size_t>(s) < num_surfaces);
}

void read_uv_indices(ByteReader& r, std::size_t n, std::vector<std::uint8_t>& out,
                     const char* field) {
  if (!r.need(n, field)) return;
  out.resize(n);
  for (std::uint8_t& i : out) i = r.u8(field);
}

}  // namespace

void read_polygons(ByteReader& r, std::uint32_t count, std::vector<Polygon>& out,
                   std::size_t num_vertices, bool check_surfaces, std::size_t num_surfaces) {
  out.resize(count);
  for (std::uint32_t k = 0; k < count; ++k) {
    Polygon& p = out[k];
    const std::size_t start = r.offset();
    p.id = r.u16("polygon.poly_id");
    const std::uint8_t n = r.u8("polygon.num_pts");
    p.stippling = r.u8("polygon.stippling");
    p.sides_type = r.i32("polygon.sides_type");
    const std::size_t surfaces_at = r.offset();
    p.pos_surface = static_cast<std::int16_t>(r.u16("polygon.pos_surface"));
    p.neg_surface = static_cast<std::int16_t>(r.u16("polygon.neg_surface"));
    if (!r.need(2 * std::size_t{n}, "polygon.vertex_ids")) return;
    if (check_surfaces &&
        (!surface_ok(p.pos_surface, num_surfaces) ||
         (p.sides_type == kSidesBoth && !surface_ok(p.neg_surface, num_surfaces)))) {
      r.fail(ErrorCode::kBadIndex, "polygon " + std::to_string(k) + " (starting" +
                                       at_offset(start) + ") has surface index " +
                                       std::to_string(p.pos_surface) + "/" +
                                       std::to_string(p.neg_surface) + at_offset(surfaces_at) +
                                       " but " + std::to_string(num_surfaces) + " surfaces");
      return;
    }
    p.vertex_ids.resize(n);
    for (std::uint16_t& v : p.vertex_ids) {
      const std::size_t at = r.offset();
      v = r.u16("polygon.vertex_ids");
      if (v >= num_vertices) {
        r.fail(ErrorCode::kBadIndex, "polygon " + std::to_string(k) + " vertex id " +
                                         std::to_string(v) + at_offset(at) + " is out of range (" +
                                         std::to_string(num_vertices) + " vertices)");
        return;
      }
    }
    // UV indices are not checked against the vertex's UV sets: retail reads an index past them
    // as UV (0, 0) (triangulate does the same), so such data is valid.
    if (p.has_pos_uvs()) read_uv_indices(r, n, p.pos_uv_indices, "polygon.pos_uv_indices");
    if (p.has_neg_uvs()) read_uv_indices(r, n, p.neg_uv_indices, "polygon.neg_uv_indices");
    if (r.failed()) return;
  }
}

void write_polygon(ByteWriter& w, const Polygon& p) {
  const std::size_t n = p.vertex_ids.size();
  ACLIGHT_CHECK(n <= 0xFF, "a polygon has at most 255 corners");
  ACLIGHT_CHECK(p.pos_uv_indices.size() == (p.has_pos_uvs() ? n : 0),
                "pos_uv_indices must hold one index per corner exactly when has_pos_uvs()");
  ACLIGHT_CHECK(p.neg_uv_indices.size() == (p.has_neg_uvs() ? n : 0),
                "neg_uv_indices must hold one index per corner exactly when has_neg_uvs()");
  w.u16(p.id);
  w.u8(static_cast<std::uint8_t>(n));
  w.u8(p.stippling);
  w.i32(p.sides_type);
  w.u16(static_cast<std::uint16_t>(p.pos_surface));
  w.u16(static_cast<std::uint16_t>(p.neg_surface));
  for (std::uint16_t v : p.vertex_ids) w.u16(v);
  for (std::uint8_t i : p.pos_uv_indices) w.u8(i);
  for (std::uint8_t i : p.neg_uv_indices) w.u8(i);
}

}  // namespace aclight::detail
