// sRGB bytes → CIELAB (D65), docs/diff.md "Colour pipeline":
//  1. decode (IEC 61966-2-1): c = v/255; lin = c <= 0.04045 ? c/12.92 : ((c+0.055)/1.055)^2.4
//  2. linear sRGB → XYZ with the sRGB primaries' matrix (IEC 61966-2-1, 4 decimals)
//  3. XYZ → L*a*b* (CIE 15:2004) against the white the same matrix gives for (1,1,1), so sRGB white
//     is exactly L* = 100, a* = b* = 0.
#include <array>
#include <cmath>

#include "aclight/image_diff.hpp"

namespace aclight {
namespace {

std::array<double, 256> make_decode_table() {
  std::array<double, 256> t{};
  for (int i = 0; i < 256; ++i) {
    const double c = i / 255.0;
    t[i] = c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
  }
  return t;
}

const std::array<double, 256>& decode_table() {
  static const std::array<double, 256> table = make_decode_table();
  return table;
}

double lab_f(double t) {
  constexpr double kDelta = 6.0 / 29.0;
  if (t > kDelta * kDelta * kDelta) return std::cbrt(t);
  return t / (3.0 * kDelta * kDelta) + 4.0 / 29.0;
}

}  // namespace

Lab srgb8_to_lab(std::uint8_t r8, std::uint8_t g8, std::uint8_t b8) {
  const auto& dec = decode_table();
  const double r = dec[r8], g = dec[g8], b = dec[b8];
  const double x = 0.4124 * r + 0.3576 * g + 0.1805 * b;
  const double y = 0.2126 * r + 0.7152 * g + 0.0722 * b;
  const double z = 0.0193 * r + 0.1192 * g + 0.9505 * b;
  constexpr double kXn = 0.4124 + 0.3576 + 0.1805;  // 0.9505
  constexpr double kYn = 0.2126 + 0.7152 + 0.0722;  // 1.0000
  constexpr double kZn = 0.0193 + 0.1192 + 0.9505;  // 1.0890
  const double fx = lab_f(x / kXn), fy = lab_f(y / kYn), fz = lab_f(z / kZn);
  return Lab{116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)};
}

}  // namespace aclight
