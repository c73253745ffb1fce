// GfxObjDegradeInfo record (GfxObjDegradeInfo::UnPack; docs/assets.md "GfxObjDegradeInfo"):
// id, u32 count, then 20 bytes per level.
#include "aclight/gfxobj.hpp"
#include "assets/asset_bytes.hpp"

namespace aclight {

Result<GfxObjDegradeInfo> decode_gfxobj_degrade(std::span<const std::uint8_t> record) {
  detail::ByteReader r(record, "gfxobj_degrade");
  GfxObjDegradeInfo info;
  info.id = r.u32("id");
  info.degrades.resize(r.count("degrades", 20));
  for (GfxObjDegrade& d : info.degrades) {
    d.gfxobj_id = r.u32("degrade.gfxobj_id");
    d.degrade_mode = r.u32("degrade.degrade_mode");
    d.min_dist = r.f32("degrade.min_dist");
    d.ideal_dist = r.f32("degrade.ideal_dist");
    d.max_dist = r.f32("degrade.max_dist");
  }
  ACLIGHT_TRY(detail::finish(r));
  return info;
}

std::vector<std::uint8_t> encode_gfxobj_degrade(const GfxObjDegradeInfo& info) {
  detail::ByteWriter w;
  w.u32(info.id);
  w.u32(static_cast<std::uint32_t>(info.degrades.size()));
  for (const GfxObjDegrade& d : info.degrades) {
    w.u32(d.gfxobj_id);
    w.u32(d.degrade_mode);
    w.f32(d.min_dist);
    w.f32(d.ideal_dist);
    w.f32(d.max_dist);
  }
  return std::move(w.bytes());
}

}  // namespace aclight
