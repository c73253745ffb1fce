// The scene lighting uniform block shared by every shader in shaders/ (issue 5): std140, one per
// frame, built from the frame's AtmosphereSnapshot and the chosen LightingModel. The shaders'
// declaration is shaders/lighting.glsl; the offsets below are asserted against std140.
//
// Layout B (the default): cell_ambient.xyz is the ambient colour already multiplied for this
// frame by the model's ambient term (FrameLighting::ambient_rgb), cell_ambient.w the number of
// active lights. Layout A (older clients): cell_ambient.xyz is the unmultiplied ambient colour,
// cell_ambient.w the ambient brightness the shader multiplies by, and the light count travels in
// `light_count` alone. Details and exactness per layout: docs/gpu.md.
#pragma once

#include <cstddef>
#include <cstdint>

#include "aclight/export.hpp"
#include "aclight/lighting.hpp"
#include "aclight/sky.hpp"

namespace aclight {

// A GLSL vec4 in std140: 16 bytes, 16-aligned. Readable as .x .. .w or [0..3].
struct alignas(16) Std140Vec4 {
  float x = 0.0f, y = 0.0f, z = 0.0f, w = 0.0f;
  float& operator[](int i) { return (&x)[i]; }
  const float& operator[](int i) const { return (&x)[i]; }
  friend bool operator==(const Std140Vec4&, const Std140Vec4&) = default;
};
static_assert(sizeof(Std140Vec4) == 16 && alignof(Std140Vec4) == 16);

enum class UboLayout : std::uint8_t { kA = 0, kB = 1 };

inline constexpr int kMaxLights = 8;

// One light slot (a std140 struct: 32 bytes, array stride 32).
//   directional (range 0): dir_and_range.xyz = the vector N is dotted with (toward the light),
//   point (range > 0): dir_and_range.xyz = the position in world space, .w = range;
//   color_and_intensity.rgb = diffuse colour per unit N·L, .w = intensity (multiplies rgb).
struct SceneLight {
  Std140Vec4 dir_and_range;
  Std140Vec4 color_and_intensity;
  friend bool operator==(const SceneLight&, const SceneLight&) = default;
};
static_assert(sizeof(SceneLight) == 32);

struct ACLIGHT_API SceneLightingUbo {
  Std140Vec4 cell_ambient;        // offset 0
  SceneLight lights[kMaxLights];  // offset 16, stride 32; lights[0] is the sun, 1..7 reserved
  float ndotl_floor = 0.0f;       // offset 272: d = max(N·L, ndotl_floor)
  float ceiling = 1.0f;           // offset 276: per-channel upper clamp (+inf: none)
  std::int32_t light_count = 0;   // offset 280: active lights (Layout A's own field; B sets it too)
  std::int32_t layout = 1;  // offset 284: UboLayout, so a shader can check it was built for it
  Std140Vec4 fog_color;     // offset 288: world fog colour (bytes / 255), a = 1
  Std140Vec4 fog_params;    // offset 304: (start, end, FOGENABLE 0/1, 0)

  // Per frame: make_frame_lighting(snapshot.lighting(), model), then packed per `layout`; the
  // fog enable is the snapshot's `fog_on` (the device's FOGENABLE), not `fog.enabled`.
  static SceneLightingUbo build(const AtmosphereSnapshot& snapshot, const LightingModel& model,
                                UboLayout layout = UboLayout::kB);
  // The same from a FrameLighting already made (Layout B only needs the FrameLighting; Layout A
  // also needs the state for the unmultiplied colour and brightness). `fog.enabled` is written
  // as the enable.
  static SceneLightingUbo from_frame(const FrameLighting& frame, const LightingState& state,
                                     const LightingModel& model, const FogState& fog,
                                     UboLayout layout = UboLayout::kB);
};

static_assert(offsetof(SceneLightingUbo, cell_ambient) == 0);
static_assert(offsetof(SceneLightingUbo, lights) == 16);
static_assert(offsetof(SceneLightingUbo, lights) + sizeof(SceneLight) * 1 == 48);
static_assert(offsetof(SceneLightingUbo, ndotl_floor) == 272);
static_assert(offsetof(SceneLightingUbo, ceiling) == 276);
static_assert(offsetof(SceneLightingUbo, light_count) == 280);
static_assert(offsetof(SceneLightingUbo, layout) == 284);
static_assert(offsetof(SceneLightingUbo, fog_color) == 288);
static_assert(offsetof(SceneLightingUbo, fog_params) == 304);
static_assert(sizeof(SceneLightingUbo) == 320);
static_assert(offsetof(SceneLight, dir_and_range) == 0);
static_assert(offsetof(SceneLight, color_and_intensity) == 16);

}  // namespace aclight
