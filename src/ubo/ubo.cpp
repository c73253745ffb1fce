// SceneLightingUbo::build (issue 5, docs/architecture.md "Public headers"): the per-frame uniform
// block. Built every frame from the snapshot, so the ambient is multiplied per frame, never at load
// time.
#include "aclight/ubo.hpp"

#include <cmath>

#include "common/colour.hpp"

namespace aclight {

namespace {

using detail::byte_to_float;

Std140Vec4 vec4(Vec3 v, float w) {
  return Std140Vec4{v.x, v.y, v.z, w};
}

// Layout A's ambient brightness for `model` (what the shader multiplies the unmultiplied colour
// by); mirrors make_frame_lighting's ambient term per model (docs/gpu.md "Layout A").
float layout_a_brightness(const LightingState& s, const LightingModel& m) {
  if (m.kind == LightingModelKind::kSeed) {
    const double len =
        std::sqrt(static_cast<double>(s.sun.x) * s.sun.x + static_cast<double>(s.sun.y) * s.sun.y +
                  static_cast<double>(s.sun.z) * s.sun.z);
    return static_cast<float>(static_cast<double>(s.ambient_level) +
                              len * static_cast<double>(m.sun_ambient_scale));
  }
  return s.ambient_level;
}

}  // namespace

SceneLightingUbo SceneLightingUbo::from_frame(const FrameLighting& f, const LightingState& state,
                                              const LightingModel& model, const FogState& fog,
                                              UboLayout layout) {
  SceneLightingUbo u;
  u.light_count = 1;  // the sun; slots 1..7 are reserved (indoors: HardwareLightingUbo)
  u.lights[0].dir_and_range = vec4(f.sun, 0.0f);
  u.lights[0].color_and_intensity = vec4(f.sun_rgb, 1.0f);
  u.ndotl_floor = f.ndotl_floor;
  u.ceiling = f.ceiling;
  u.layout = static_cast<std::int32_t>(layout);
  if (layout == UboLayout::kB) {
    u.cell_ambient = vec4(f.ambient_rgb, static_cast<float>(u.light_count));
  } else if (model.kind == LightingModelKind::kRetailObject || model.baked_cell_ambient) {
    // The D3D ambient is quantised after the multiply (PrimD3DRender::UpdateLightsInternal,
    // docs/lighting.md "retail-object"), and a baked legacy ambient has no brightness of its own:
    // both travel already multiplied, brightness 1.
    u.cell_ambient = vec4(f.ambient_rgb, 1.0f);
  } else {
    const Color8 a = state.ambient_color;
    u.cell_ambient = Std140Vec4{byte_to_float(a.r), byte_to_float(a.g), byte_to_float(a.b),
                                layout_a_brightness(state, model)};
  }
  u.fog_color = Std140Vec4{byte_to_float(fog.color.r), byte_to_float(fog.color.g),
                           byte_to_float(fog.color.b), 1.0f};
  u.fog_params = Std140Vec4{fog.min, fog.max, fog.enabled ? 1.0f : 0.0f, 0.0f};
  return u;
}

SceneLightingUbo SceneLightingUbo::build(const AtmosphereSnapshot& snapshot,
                                         const LightingModel& model, UboLayout layout) {
  const LightingState state = snapshot.lighting();
  // fog_params.z is the device's FOGENABLE (fog_on), which stays on with the last range when the
  // keyframes stop defining fog (LScape::UseTime; docs/gpu.md "Fog").
  FogState device = snapshot.fog;
  device.enabled = snapshot.fog_on;
  return from_frame(make_frame_lighting(state, model), state, model, device, layout);
}

}  // namespace aclight
