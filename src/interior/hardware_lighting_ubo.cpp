// HardwareLightingUbo::build: the device's ambient and eight light slots as the std140 block of
// shaders/d3d_lighting.glsl, with the per-light constants prepared on the CPU (unit direction,
// spot cosines) so that the CPU reference and the shader start from the same floats
// (docs/interior.md "Hardware lights").
#include <cmath>

#include "aclight/d3d_lighting.hpp"
#include "lighting/lighting_detail.hpp"

namespace aclight {

HardwareLightingUbo HardwareLightingUbo::build(const D3DLightingState& state) {
  using detail::byte_to_float;
  HardwareLightingUbo u{};
  u.ambient = Std140Vec4{byte_to_float(state.ambient.r), byte_to_float(state.ambient.g),
                         byte_to_float(state.ambient.b), 1.0f};
  for (int k = 0; k < kHardwareLightSlots; ++k) {
    HardwareLightSlot& s = u.lights[k];
    s = HardwareLightSlot{};
    if (!state.lights[k]) continue;  // type 0: off
    const HardwareLight& h = *state.lights[k];
    s.position_range = Std140Vec4{h.position.x, h.position.y, h.position.z, h.range};
    // D3D normalises Direction itself: x/|x| per component, in float, the dot product
    // associated as the shaders' x*x + (y*y + z*z); a zero direction stays zero.
    const Vec3 d = h.direction;
    const float len = std::sqrt(d.x * d.x + (d.y * d.y + d.z * d.z));
    const Vec3 u_dir = len > 0.0f ? Vec3{d.x / len, d.y / len, d.z / len} : Vec3{};
    s.direction_type =
        Std140Vec4{u_dir.x, u_dir.y, u_dir.z, static_cast<float>(static_cast<int>(h.type))};
    s.diffuse = Std140Vec4{h.diffuse.x, h.diffuse.y, h.diffuse.z, 0.0f};
    s.attenuation = Std140Vec4{h.attenuation0, h.attenuation1, h.attenuation2, h.falloff};
    s.spot = Std140Vec4{static_cast<float>(std::cos(static_cast<double>(h.theta) / 2.0)),
                        static_cast<float>(std::cos(static_cast<double>(h.phi) / 2.0)), 0.0f, 0.0f};
  }
  return u;
}

}  // namespace aclight
