// Where a Setup's parts and lights go when the object is placed (CPartArray::SetPlacementFrame,
// CPartArray::UpdateParts, CPartArray::SetScaleInternal, CPartArray::InitLights,
// CSetup::makeSimpleSetup; docs/assets.md "Placing a Setup's parts").
#include "aclight/setup.hpp"

namespace aclight {

LightType light_type(const LightInfo& light, LightKeyRule rule) {
  if (rule == LightKeyRule::kDictionaryKey) return LightType::kPoint;
  if (light.key == 1) return LightType::kDirectional;
  if (light.key == 2) return LightType::kSpot;
  return LightType::kPoint;
}

const AnimFrame* find_placement(const Setup& setup, std::uint32_t key) {
  for (const PlacementFrame& pf : setup.placement_frames)
    if (pf.key == key) return &pf.frame;
  return nullptr;
}

const AnimFrame* default_placement(const Setup& setup) {
  // SetPlacementFrame(0x65) falls back to the Default placement.
  if (const AnimFrame* resting = find_placement(setup, kPlacementResting)) return resting;
  return find_placement(setup, kPlacementDefault);
}

std::vector<PartPlacement> place_parts(const Setup& setup, const AnimFrame* placement,
                                       const Frame& object_frame, Vec3 object_scale) {
  std::vector<PartPlacement> out(setup.parts.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    PartPlacement& p = out[i];
    p.gfxobj_id = setup.parts[i];
    if (placement && i < placement->frames.size()) p.local = placement->frames[i];
    p.world = combine_frames(object_frame, p.local, object_scale);
    p.scale = object_scale;
    if (i < setup.default_scale.size()) {
      const Vec3& d = setup.default_scale[i];
      p.scale = Vec3{d.x * object_scale.x, d.y * object_scale.y, d.z * object_scale.z};
    }
  }
  return out;
}

std::vector<PartPlacement> place_parts(const Setup& setup, const Frame& object_frame,
                                       Vec3 object_scale) {
  return place_parts(setup, default_placement(setup), object_frame, object_scale);
}

Frame light_world_frame(const LightInfo& light, const Frame& object_frame) {
  return combine_frames(object_frame, light.offset);
}

Setup make_simple_setup(std::uint32_t gfxobj_id) {
  Setup s;
  s.parts = {gfxobj_id};
  PlacementFrame pf;
  pf.key = kPlacementDefault;
  pf.frame.frames = {Frame{}};
  s.placement_frames = {pf};
  return s;
}

}  // namespace aclight
