// Conversions as the retail x87 code performs them (docs/lighting.md "Float versus x87 double").
#pragma once

#include <cmath>
#include <cstdint>

namespace aclight::detail {

// __ftol2-style truncation toward zero to a 64-bit integer (docs/lighting.md "Float versus x87
// double"). Out of range or NaN gives the x87 "integer indefinite" 0x8000000000000000, as fistp
// does, instead of C++ UB.
inline std::int64_t ftol64(double v) {
  if (!(v > -9223372036854775808.0 && v < 9223372036854775808.0)) return INT64_MIN;
  return static_cast<std::int64_t>(v);
}

// The low 32 bits of ftol64, as an int (what `(int)x` of a double compiles to in retail).
inline std::int32_t ftol32(double v) {
  return static_cast<std::int32_t>(
      static_cast<std::uint32_t>(static_cast<std::uint64_t>(ftol64(v))));
}

// The low 8 bits of ftol64: a colour byte, wrapping mod 256 (SkyDesc::GetLighting, docs/sky.md "Day
// groups, brackets, lerps").
inline std::uint8_t ftol_low8(double v) {
  return static_cast<std::uint8_t>(static_cast<std::uint64_t>(ftol64(v)) & 0xFFu);
}

// double π/180, bits 0x3F91DF46A2529D39 (docs/lighting.md "Float versus x87 double").
inline constexpr double kDegToRad = 0.017453292519943295;

}  // namespace aclight::detail
