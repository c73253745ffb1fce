// Private helpers shared by the lighting sources (not part of the public API).
#pragma once

#include <cmath>
#include <cstdint>

#include "aclight/lighting.hpp"

namespace aclight::lighting_detail {

// RGBColor::SetColor32 (spec §0.2): float(byte · f255). The product of an 8-bit integer and a
// 24-bit float is exact in double, so one float multiply gives the same single rounding.
inline float byte_to_float(std::uint8_t b) {
  return static_cast<float>(static_cast<double>(b) * static_cast<double>(kByteToFloat));
}

// D3DRS_AMBIENT quantisation (PrimD3DRender::UpdateLightsInternal, docs/lighting.md): 255 if
// v >= 1; trunc(v·255 + 0.5), i.e. round half up, if 0 < v < 1; 0 otherwise (NaN included).
// Evaluated in double (x87).
inline std::uint8_t quantise_ambient(float v) {
  if (v >= 1.0f) return 255;
  if (v > 0.0f)
    return static_cast<std::uint8_t>(static_cast<int>(static_cast<double>(v) * 255.0 + 0.5));
  return 0;
}

// The older clients' cell ambient amb_color/255 · amb_bright, in float arithmetic.
inline Rgb legacy_cell_ambient(const LightingState& s) {
  const float l = s.ambient_level;
  return Rgb{byte_to_float(s.ambient_color.r) * l, byte_to_float(s.ambient_color.g) * l,
             byte_to_float(s.ambient_color.b) * l};
}

}  // namespace aclight::lighting_detail
