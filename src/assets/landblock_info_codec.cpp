// LandBlockInfo record (CLandBlockInfo::UnPack, CBldPortal::UnPack, PackableHashTable::Pack;
// docs/assets.md "LandBlockInfo"). The building count and the pack mask share one u32 (low and
// high halves), as do the restriction count and bucket count.
#include <string>

#include "aclight/landblock_info.hpp"
#include "assets/asset_bytes.hpp"

namespace aclight {

using detail::ByteReader;
using detail::ByteWriter;

namespace {

constexpr std::size_t kMinBuildingSize = 4 + detail::kFrameSize + 4 + 4;
constexpr std::size_t kMinPortalSize = 8;

void read_static_object(ByteReader& r, StaticObject& o, const char* field) {
  o.id = r.u32(field);
  o.frame = detail::read_frame(r, field);
}

void write_static_object(ByteWriter& w, const StaticObject& o) {
  w.u32(o.id);
  detail::write_frame(w, o.frame);
}

}  // namespace

Result<LandBlockInfo> decode_landblock_info(std::span<const std::uint8_t> record) {
  ByteReader r(record, "landblock_info");
  LandBlockInfo info;
  info.id = r.u32("id");
  info.num_cells = r.u32("num_cells");
  info.objects.resize(detail::u32_count(r, "objects", detail::kStaticObjectSize));
  for (StaticObject& o : info.objects) read_static_object(r, o, "object");
  const std::uint16_t nb = detail::u16_count(r, "buildings", kMinBuildingSize);
  info.pack_mask = r.u16("pack_mask");
  info.buildings.resize(nb);
  for (BuildInfo& b : info.buildings) {
    b.model_id = r.u32("building.model_id");
    b.frame = detail::read_frame(r, "building.frame");
    b.num_leaves = r.u32("building.num_leaves");
    b.portals.resize(detail::u32_count(r, "building.portals", kMinPortalSize));
    for (BuildingPortal& p : b.portals) {
      p.flags = r.u16("building_portal.flags");
      p.other_cell_id = r.u16("building_portal.other_cell_id");
      p.other_portal_id = r.u16("building_portal.other_portal_id");
      const std::uint16_t ns = detail::u16_count(r, "building_portal.stab_list", 2);
      p.stab_list.resize(ns);
      for (std::uint16_t& s : p.stab_list) s = r.u16("building_portal.stab_list");
      // CBldPortal::UnPack skips 2 bytes after an odd stab count.
      if (ns & 1) detail::zero_pad(r, 2, "building_portal.stab_list");
      if (r.failed()) break;
    }
    if (r.failed()) break;
  }
  if (!r.failed() && (info.pack_mask & kLandBlockInfoHasRestrictions)) {
    const std::uint16_t n = detail::u16_count(r, "restrictions", 8);
    info.restriction_bucket_count = r.u16("restrictions.bucket_count");
    info.restrictions.resize(n);
    for (RestrictionEntry& e : info.restrictions) {
      e.key = r.u32("restriction.key");
      e.value = r.u32("restriction.value");
    }
  }
  ACLIGHT_TRY(detail::finish(r));
  return info;
}

std::vector<std::uint8_t> encode_landblock_info(const LandBlockInfo& info) {
  ACLIGHT_CHECK(info.buildings.size() <= 0xFFFF, "a LandBlockInfo holds at most 65535 buildings");
  ACLIGHT_CHECK(info.restrictions.size() <= 0xFFFF,
                "a LandBlockInfo holds at most 65535 restrictions");
  const bool table = (info.pack_mask & kLandBlockInfoHasRestrictions) || !info.restrictions.empty();
  std::uint16_t mask = info.pack_mask;
  if (table) mask |= kLandBlockInfoHasRestrictions;

  ByteWriter w;
  w.u32(info.id);
  w.u32(info.num_cells);
  w.u32(static_cast<std::uint32_t>(info.objects.size()));
  for (const StaticObject& o : info.objects) write_static_object(w, o);
  w.u16(static_cast<std::uint16_t>(info.buildings.size()));
  w.u16(mask);
  for (const BuildInfo& b : info.buildings) {
    w.u32(b.model_id);
    detail::write_frame(w, b.frame);
    w.u32(b.num_leaves);
    w.u32(static_cast<std::uint32_t>(b.portals.size()));
    for (const BuildingPortal& p : b.portals) {
      ACLIGHT_CHECK(p.stab_list.size() <= 0xFFFF, "a building portal holds at most 65535 stabs");
      w.u16(p.flags);
      w.u16(p.other_cell_id);
      w.u16(p.other_portal_id);
      w.u16(static_cast<std::uint16_t>(p.stab_list.size()));
      for (std::uint16_t s : p.stab_list) w.u16(s);
      if (p.stab_list.size() & 1) w.u16(0);
    }
  }
  if (table) {
    w.u16(static_cast<std::uint16_t>(info.restrictions.size()));
    w.u16(info.restriction_bucket_count);
    for (const RestrictionEntry& e : info.restrictions) {
      w.u32(e.key);
      w.u32(e.value);
    }
  }
  return std::move(w.bytes());
}

}  // namespace aclight
