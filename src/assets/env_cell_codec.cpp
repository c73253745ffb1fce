// EnvCell record (CEnvCell::UnPack, Pack, CCellPortal::UnPack; docs/assets.md "EnvCell"): the
// three counts are packed together after the cell id, static objects follow when flag 0x2 is
// set and the restriction object when flag 0x8 is; no alignment anywhere.
#include <string>

#include "aclight/env_cell.hpp"
#include "assets/asset_bytes.hpp"

namespace aclight {

using detail::ByteReader;
using detail::ByteWriter;

Result<EnvCell> decode_env_cell(std::span<const std::uint8_t> record) {
  ByteReader r(record, "env_cell");
  EnvCell c;
  c.id = r.u32("id");
  c.flags = r.u32("flags");
  c.cell_id = r.u32("cell_id");
  const std::size_t counts_at = r.offset();
  const std::uint8_t ns = r.u8("num_surfaces");
  const std::uint8_t np = r.u8("num_portals");
  const std::uint16_t nv = r.u16("num_visible_cells");
  if (r.failed()) return r.error();
  const std::size_t least =
      2 * std::size_t{ns} + 4 + detail::kFrameSize + 8 * std::size_t{np} + 2 * std::size_t{nv};
  if (least > r.remaining()) {
    r.fail(ErrorCode::kBadCount, "counts" + detail::at_offset(counts_at) + " (" +
                                     std::to_string(ns) + " surfaces, " + std::to_string(np) +
                                     " portals, " + std::to_string(nv) +
                                     " visible cells) need more than the " +
                                     std::to_string(r.remaining()) + " bytes remaining");
    return r.error();
  }
  c.surfaces.resize(ns);
  for (std::uint16_t& s : c.surfaces) s = r.u16("surfaces");
  c.environment_id = r.u16("environment_id");
  c.cell_struct = r.u16("cell_struct");
  c.position = detail::read_frame(r, "position");
  c.portals.resize(np);
  for (CellPortal& p : c.portals) {
    p.flags = r.u16("portal.flags");
    p.polygon_id = r.u16("portal.polygon_id");
    p.other_cell_id = r.u16("portal.other_cell_id");
    p.other_portal_id = r.u16("portal.other_portal_id");
  }
  c.visible_cells.resize(nv);
  for (std::uint16_t& v : c.visible_cells) v = r.u16("visible_cells");
  if (c.flags & kEnvCellHasStaticObjects) {
    c.static_objects.resize(detail::u32_count(r, "static_objects", detail::kStaticObjectSize));
    for (StaticObject& o : c.static_objects) {
      o.id = r.u32("static_object.id");
      o.frame = detail::read_frame(r, "static_object.frame");
    }
  }
  if (c.flags & kEnvCellHasRestrictionObject) c.restriction_obj = r.u32("restriction_obj");
  ACLIGHT_TRY(detail::finish(r));
  return c;
}

std::vector<std::uint8_t> encode_env_cell(const EnvCell& c) {
  ACLIGHT_CHECK(c.surfaces.size() <= 0xFF, "an EnvCell holds at most 255 surfaces");
  ACLIGHT_CHECK(c.portals.size() <= 0xFF, "an EnvCell holds at most 255 portals");
  ACLIGHT_CHECK(c.visible_cells.size() <= 0xFFFF, "an EnvCell holds at most 65535 visible cells");
  const bool statics = (c.flags & kEnvCellHasStaticObjects) || !c.static_objects.empty();
  const bool restriction = (c.flags & kEnvCellHasRestrictionObject) || c.restriction_obj != 0;
  std::uint32_t flags = c.flags;
  if (statics) flags |= kEnvCellHasStaticObjects;
  if (restriction) flags |= kEnvCellHasRestrictionObject;

  ByteWriter w;
  w.u32(c.id);
  w.u32(flags);
  w.u32(c.cell_id);
  w.u8(static_cast<std::uint8_t>(c.surfaces.size()));
  w.u8(static_cast<std::uint8_t>(c.portals.size()));
  w.u16(static_cast<std::uint16_t>(c.visible_cells.size()));
  for (std::uint16_t s : c.surfaces) w.u16(s);
  w.u16(c.environment_id);
  w.u16(c.cell_struct);
  detail::write_frame(w, c.position);
  for (const CellPortal& p : c.portals) {
    w.u16(p.flags);
    w.u16(p.polygon_id);
    w.u16(p.other_cell_id);
    w.u16(p.other_portal_id);
  }
  for (std::uint16_t v : c.visible_cells) w.u16(v);
  if (statics) {
    w.u32(static_cast<std::uint32_t>(c.static_objects.size()));
    for (const StaticObject& o : c.static_objects) {
      w.u32(o.id);
      detail::write_frame(w, o.frame);
    }
  }
  if (restriction) w.u32(c.restriction_obj);
  return std::move(w.bytes());
}

}  // namespace aclight
