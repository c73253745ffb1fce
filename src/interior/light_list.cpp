// Render::insert_light: the static and dynamic light lists, sorted by squared distance to the
// current cell's origin and capped (docs/interior.md "Light lists").
#include "aclight/light_slots.hpp"

namespace aclight {

float light_distance_sq(const StaticLight& light, Vec3 cell_origin) {
  if (light.type == LightType::kDirectional) return 0.0f;  // directional lights sort first
  const double dx = static_cast<double>(light.position.x) - cell_origin.x;
  const double dy = static_cast<double>(light.position.y) - cell_origin.y;
  const double dz = static_cast<double>(light.position.z) - cell_origin.z;
  return static_cast<float>((dz * dz + dy * dy) + dx * dx);
}

LightList::LightList(std::size_t capacity) : capacity_(capacity) {
  lights_.reserve(capacity);
}

bool LightList::insert(std::uint32_t id, const StaticLight& light, Vec3 cell_origin) {
  const float dsq = light_distance_sq(light, cell_origin);
  // After every listed light that is not farther (equal distances keep their arrival order).
  std::size_t at = 0;
  while (at < lights_.size() && !(dsq < lights_[at].distance_sq)) ++at;
  if (at >= capacity_) return false;
  lights_.insert(lights_.begin() + static_cast<std::ptrdiff_t>(at), ListedLight{id, light, dsq});
  if (lights_.size() > capacity_) lights_.pop_back();
  return true;
}

}  // namespace aclight
