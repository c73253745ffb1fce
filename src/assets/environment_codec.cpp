// Environment record and its cell structs (CEnvironment::UnPack, CCellStruct::UnPack;
// docs/assets.md "Environment"). A cell struct holds three counts, the vertex array, the drawing
// polygons, the portal polygon ids, a pad to 4, the cell tree, the physics polygons and tree, a
// bool32 (read without aligning first), the drawing tree when that is set, and a final pad to 4.
#include <string>

#include "aclight/environment.hpp"
#include "assets/asset_bytes.hpp"
#include "assets/geometry_codec.hpp"

namespace aclight {

using detail::ByteReader;
using detail::ByteWriter;

namespace {

// id + three counts, an empty vertex array, a LEAF cell tree, a LEAF physics tree and the bool.
constexpr std::size_t kMinCellStructSize = 16 + 8 + 8 + 32 + 4;

void read_cell_struct(ByteReader& r, CellStruct& c) {
  c.id = r.u32("cell_struct.id");
  const std::size_t counts_at = r.offset();
  const std::uint32_t npoly = r.u32("cell_struct.num_polygons");
  const std::uint32_t nphys = r.u32("cell_struct.num_physics_polygons");
  const std::uint32_t nport = r.u32("cell_struct.num_portals");
  if (r.failed()) return;
  const std::uint64_t least =
      (std::uint64_t{npoly} + nphys) * detail::kMinPolygonSize + std::uint64_t{nport} * 2;
  if (least > r.remaining()) {
    r.fail(ErrorCode::kBadCount, "cell struct counts" + detail::at_offset(counts_at) + " (" +
                                     std::to_string(npoly) + " polygons, " + std::to_string(nphys) +
                                     " physics polygons, " + std::to_string(nport) +
                                     " portals) need more than the " +
                                     std::to_string(r.remaining()) + " bytes remaining");
    return;
  }
  detail::read_vertex_array(r, c.vertices);
  // Surfaces index the EnvCell's list, unknown here; triangulate() checks them.
  detail::read_polygons(r, npoly, c.polygons, c.vertices.size(), false, 0);
  if (r.failed()) return;
  c.portals.resize(nport);
  for (std::uint16_t& p : c.portals) {
    const std::size_t at = r.offset();
    p = r.u16("cell_struct.portals");
    if (!r.failed() && p >= c.polygons.size()) {
      r.fail(ErrorCode::kBadIndex, "portal polygon id " + std::to_string(p) +
                                       detail::at_offset(at) + " is out of range (" +
                                       std::to_string(c.polygons.size()) + " polygons)");
      return;
    }
  }
  detail::align4_zero(r, "cell_struct.portals");
  if (r.failed()) return;
  detail::read_bsp(r, BspTreeType::kCell, 0, c.cell_bsp);
  if (r.failed()) return;
  detail::read_polygons(r, nphys, c.physics_polygons, c.vertices.size(), false, 0);
  if (r.failed()) return;
  detail::read_bsp(r, BspTreeType::kPhysics, c.physics_polygons.size(), c.physics_bsp);
  c.has_drawing_bsp = r.u32("cell_struct.has_drawing_bsp");
  if (!r.failed() && c.has_drawing_bsp != 0)
    detail::read_bsp(r, BspTreeType::kDrawing, c.polygons.size(), c.drawing_bsp);
  detail::align4_zero(r, "cell_struct end");
}

void write_cell_struct(ByteWriter& w, const CellStruct& c) {
  for (std::uint16_t p : c.portals)
    ACLIGHT_CHECK(p < c.polygons.size(), "a portal must name one of the cell struct's polygons");
  w.u32(c.id);
  w.u32(static_cast<std::uint32_t>(c.polygons.size()));
  w.u32(static_cast<std::uint32_t>(c.physics_polygons.size()));
  w.u32(static_cast<std::uint32_t>(c.portals.size()));
  detail::write_vertex_array(w, c.vertices);
  for (const Polygon& p : c.polygons) detail::write_polygon(w, p);
  for (std::uint16_t p : c.portals) w.u16(p);
  w.align4();
  detail::write_bsp(w, c.cell_bsp, BspTreeType::kCell, 0);
  for (const Polygon& p : c.physics_polygons) detail::write_polygon(w, p);
  detail::write_bsp(w, c.physics_bsp, BspTreeType::kPhysics, c.physics_polygons.size());
  const std::uint32_t has_drawing =
      c.drawing_bsp.empty() ? 0u : (c.has_drawing_bsp != 0 ? c.has_drawing_bsp : 1u);
  w.u32(has_drawing);
  if (has_drawing != 0)
    detail::write_bsp(w, c.drawing_bsp, BspTreeType::kDrawing, c.polygons.size());
  w.align4();
}

}  // namespace

Result<Environment> decode_environment(std::span<const std::uint8_t> record) {
  ByteReader r(record, "environment");
  Environment e;
  e.id = r.u32("id");
  e.cell_structs.resize(detail::u32_count(r, "cell_structs", kMinCellStructSize));
  for (CellStruct& c : e.cell_structs) {
    read_cell_struct(r, c);
    if (r.failed()) break;
  }
  ACLIGHT_TRY(detail::finish(r));
  return e;
}

std::vector<std::uint8_t> encode_environment(const Environment& e) {
  ByteWriter w;
  w.u32(e.id);
  w.u32(static_cast<std::uint32_t>(e.cell_structs.size()));
  for (const CellStruct& c : e.cell_structs) write_cell_struct(w, c);
  return std::move(w.bytes());
}

}  // namespace aclight
