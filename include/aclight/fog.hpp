// Retail distance fog as the D3D device applies it (SetDefaultD3DStates: FOGVERTEXMODE LINEAR,
// RANGEFOGENABLE TRUE; docs/gpu.md "Fog"): a factor per vertex from the radial eye-to-vertex
// distance, interpolated across the triangle, blending the final colour toward the fog colour.
// This is the CPU reference the shaders (shaders/lighting.glsl) follow in the same float order.
#pragma once

#include "aclight/export.hpp"
#include "aclight/lighting.hpp"
#include "aclight/types.hpp"

namespace aclight {

// The radial distance from the eye, in float: sqrt(dx·dx + (dy·dy + dz·dz)) with d = v − eye.
ACLIGHT_API float fog_distance(Vec3 eye, Vec3 vertex);

// The linear fog factor f = clamp01((end − d)/(end − start)): 1 (no fog) nearer than `start`,
// 0 (all fog) beyond `end`. With end == start it is a step: 1 nearer than `end`, else 0.
ACLIGHT_API float fog_factor(float distance, float start, float end);

// The fog blend of the device, per channel: f·c + (1 − f)·fog (the order of GLSL mix(fog, c, f):
// fog·(1 − f) + c·f).
ACLIGHT_API Rgb apply_fog(Rgb colour, float f, Rgb fog);

// Whether the device fogs a draw (SetFFFogEnable, SetFFFogAlphaDisabled): FOGENABLE is on (the
// snapshot's `fog_on`: a tick ran with the player's option on), the camera does not disable it
// (SmartBox::DisableFogging, map and look-down views) and the surface is not additive
// (D3DPolyRender::SetSurface turns fog off for CSurface type bit 0x10000).
ACLIGHT_API bool fog_applies(bool fog_enable, bool system_disabled, bool additive_surface);

}  // namespace aclight
