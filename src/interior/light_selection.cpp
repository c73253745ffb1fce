// The per-draw light selections: useSunlightSet, minimize_object_lighting and
// minimize_envcell_lighting (docs/interior.md "Slots").
#include "aclight/light_slots.hpp"

namespace aclight {

SlotActions use_sunlight_set(HardwareLightSlots& slots) {
  slots.reset();
  slots.add(SlotLight{LightClass::kSun, 0});
  return slots.enable();
}

bool light_reaches(const StaticLight& light, Vec3 center, float radius) {
  if (light.type != LightType::kPoint) return true;
  const double dx = static_cast<double>(light.position.x) - center.x;
  const double dy = static_cast<double>(light.position.y) - center.y;
  const double dz = static_cast<double>(light.position.z) - center.z;
  const double reach = static_cast<double>(light.falloff) + static_cast<double>(radius);
  return (dx * dx + dy * dy) + dz * dz <= reach * reach;
}

SlotActions minimize_object_lighting(HardwareLightSlots& slots, const LightList& dynamic_lights,
                                     const LightList& static_lights, Vec3 center, float radius) {
  slots.reset();
  for (const ListedLight& l : dynamic_lights.lights()) {
    if (light_reaches(l.light, center, radius)) slots.add(SlotLight{LightClass::kDynamic, l.id});
  }
  for (const ListedLight& l : static_lights.lights()) {
    if (slots.occupied() >= kHardwareLightSlots) break;
    if (light_reaches(l.light, center, radius)) slots.add(SlotLight{LightClass::kStatic, l.id});
  }
  return slots.enable();
}

SlotActions minimize_envcell_lighting(HardwareLightSlots& slots, const LightList& dynamic_lights) {
  slots.reset();
  for (const ListedLight& l : dynamic_lights.lights()) {
    slots.add(SlotLight{LightClass::kDynamic, l.id});  // beyond 8: dropped by add
  }
  return slots.enable();
}

}  // namespace aclight
