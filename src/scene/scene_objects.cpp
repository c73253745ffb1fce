// object_parts and landblock_parts: CPhysicsObj::makeObject's Setup (or makeSimpleSetup for a
// bare GfxObj) at the placement CPartArray::SetPlacementFrame picks, and the landblock offset of
// LandBlockInfo frames (docs/gpu.md "Objects").
#include "aclight/scene_objects.hpp"

#include <cstdio>

#include "aclight/asset_cache.hpp"
#include "aclight/setup.hpp"

namespace aclight {

Result<std::vector<ScenePart>> object_parts(const AssetCache& assets, std::uint32_t id,
                                            const Frame& frame) {
  std::vector<ScenePart> out;
  const std::uint32_t type = id >> 24;
  if (type == 0x01) {
    out.push_back(ScenePart{id, frame, Vec3{1.0f, 1.0f, 1.0f}});
    return out;
  }
  if (type != 0x02) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "object 0x%08X is neither a GfxObj (0x01) nor a Setup (0x02)",
                  id);
    return Error{ErrorCode::kBadValue, buf};
  }
  ACLIGHT_TRY_ASSIGN(const AssetPtr<Setup> setup, assets.setup(id));
  for (const PartPlacement& p : place_parts(*setup, frame)) {
    if (p.gfxobj_id == 0) continue;
    out.push_back(ScenePart{p.gfxobj_id, p.world, p.scale});
  }
  return out;
}

Result<std::vector<ScenePart>> landblock_parts(const AssetCache& assets,
                                               const LandBlockInfo& info) {
  const float ox = static_cast<float>((info.id >> 24) & 0xFF) * 192.0f;
  const float oy = static_cast<float>((info.id >> 16) & 0xFF) * 192.0f;
  std::vector<ScenePart> out;
  auto add = [&](std::uint32_t id, Frame f) -> Status {
    f.origin.x += ox;
    f.origin.y += oy;
    ACLIGHT_TRY_ASSIGN(std::vector<ScenePart> parts, object_parts(assets, id, f));
    out.insert(out.end(), parts.begin(), parts.end());
    return {};
  };
  for (const StaticObject& o : info.objects) ACLIGHT_TRY(add(o.id, o.frame));
  for (const BuildInfo& b : info.buildings) ACLIGHT_TRY(add(b.model_id, b.frame));
  return out;
}

}  // namespace aclight
