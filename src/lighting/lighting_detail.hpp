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

// The older clients' cell ambient amb_color/255 · amb_bright, in float arithmetic.
inline Rgb legacy_cell_ambient(const LightingState& s) {
  const float l = s.ambient_level;
  return Rgb{byte_to_float(s.ambient_color.r) * l, byte_to_float(s.ambient_color.g) * l,
             byte_to_float(s.ambient_color.b) * l};
}

}  // namespace aclight::lighting_detail
