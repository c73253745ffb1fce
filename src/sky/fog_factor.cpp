// The device's linear range fog (SetDefaultD3DStates, SetFFFogEnable, SetFFFogAlphaDisabled;
// docs/gpu.md "Fog"): the CPU reference of shaders/lighting.glsl's acl_fog_factor.
#include <cmath>

#include "aclight/fog.hpp"

namespace aclight {

float fog_distance(Vec3 eye, Vec3 vertex) {
  const float dx = vertex.x - eye.x, dy = vertex.y - eye.y, dz = vertex.z - eye.z;
  const float yz = dy * dy + dz * dz;
  return std::sqrt(dx * dx + yz);
}

float fog_factor(float distance, float start, float end) {
  const float span = end - start;
  if (span == 0.0f) return distance < end ? 1.0f : 0.0f;
  const float f = (end - distance) / span;
  if (!(f > 0.0f)) return 0.0f;  // NaN (an infinite distance) fogs fully
  return f < 1.0f ? f : 1.0f;
}

Rgb apply_fog(Rgb c, float f, Rgb fog) {
  const float g = 1.0f - f;
  return Rgb{fog.r * g + c.r * f, fog.g * g + c.g * f, fog.b * g + c.b * f};
}

bool fog_applies(bool fog_enable, bool system_disabled, bool additive_surface) {
  return fog_enable && !system_disabled && !additive_surface;
}

}  // namespace aclight
