// PrimD3DRender::config_hardware_light, with Render::insert_light's colour quantisation: a
// LIGHTINFO as the D3DLIGHT9 the device gets (docs/interior.md "Hardware lights").
#include <cmath>
#include <cstdint>

#include "aclight/d3d_lighting.hpp"
#include "lighting/lighting_detail.hpp"

namespace aclight {

namespace {

// trunc(c·255) kept as a byte: the low 8 bits of the 64-bit truncation (__ftol2). Values the
// conversion cannot represent (NaN, |x| ≥ 2^63) give the "integer indefinite" 0x8000…0000,
// whose low byte is 0.
std::uint8_t truncated_byte(float c) {
  const double x = static_cast<double>(c) * 255.0;
  if (!(std::fabs(x) < 9223372036854775808.0)) return 0;
  return static_cast<std::uint8_t>(static_cast<std::uint64_t>(static_cast<std::int64_t>(x)));
}

float quantised_times(float c, float intensity) {
  const float q = detail::byte_to_float(truncated_byte(c));
  return static_cast<float>(static_cast<double>(q) * static_cast<double>(intensity));
}

}  // namespace

HardwareLight config_hardware_light(const StaticLight& light, float range_adjust) {
  HardwareLight h;
  switch (light.type) {
    case LightType::kDirectional:
      h.type = D3DLightType::kDirectional;
      break;
    case LightType::kSpot:
      h.type = D3DLightType::kSpot;
      break;
    case LightType::kPoint:
    default:
      h.type = D3DLightType::kPoint;
      break;
  }
  // Diffuse = colour × intensity; Ambient = Specular = 0 (not kept).
  h.diffuse = Vec3{quantised_times(light.color.x, light.intensity),
                   quantised_times(light.color.y, light.intensity),
                   quantised_times(light.color.z, light.intensity)};
  h.position = light.position;
  h.direction = light.direction;  // the heading, as the client copies it
  h.range =
      static_cast<float>(static_cast<double>(light.falloff) * static_cast<double>(range_adjust));
  h.attenuation0 = 0.0f;  // (0, 1, 0): atten = 1/d
  h.attenuation1 = 1.0f;
  h.attenuation2 = 0.0f;
  h.falloff = 1.0f;
  h.theta = light.cone_angle;  // Theta = Phi: a hard-edged cone
  h.phi = light.cone_angle;
  return h;
}

}  // namespace aclight
