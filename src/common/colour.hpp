// Colour bytes to floats, the one conversion every area uses (docs/lighting.md "Bytes").
// Retail's RGBColor::SetColor32 turns a colour byte into float(byte · float(1/255)), and every
// brightness-scaled colour (SkyDesc::GetLighting's pre-multiplied sun and ambient, the older
// clients' cell ambient) is that float times a float brightness, stored as float.
#pragma once

#include <cstdint>

#include "aclight/types.hpp"

namespace aclight::detail {

// float(byte · float(1/255)). The product of an 8-bit integer and a 24-bit float is exact in
// double, so this is one rounding, the same as the float multiply float(byte) · kByteToFloat.
inline float byte_to_float(std::uint8_t b) {
  return static_cast<float>(static_cast<double>(b) * static_cast<double>(kByteToFloat));
}

// byte_to_float(c) · bright per channel, stored as float. The product of two floats is exact in
// double, so this equals the float multiply as well: one rounding (bit patterns pinned by the
// sky keyframe and snapshot tests).
inline Vec3 scale_color(Color8 c, float bright) {
  const auto ch = [bright](std::uint8_t v) {
    return static_cast<float>(static_cast<double>(byte_to_float(v)) * static_cast<double>(bright));
  };
  return Vec3{ch(c.r), ch(c.g), ch(c.b)};
}

}  // namespace aclight::detail
