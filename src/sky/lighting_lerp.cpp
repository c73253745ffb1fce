// SkyDesc::GetLighting (docs/sky.md "Day groups, brackets, lerps").
#include <cmath>

#include "aclight/sky.hpp"
#include "sky/retail_math.hpp"

namespace aclight {

namespace {

std::uint8_t lerp_byte(std::uint8_t b, std::uint8_t a, double r, bool float_lerp) {
  // ((double)A − (double)B)·r + (double)B, then truncation toward 0 and the low 8 bits.
  const double v = (static_cast<double>(a) - static_cast<double>(b)) * r + static_cast<double>(b);
  if (float_lerp) {  // NON-RETAIL: round to nearest, clamp to the byte range
    if (!(v > 0.0)) return 0;
    if (v >= 255.0) return 255;
    return static_cast<std::uint8_t>(std::floor(v + 0.5));
  }
  return detail::ftol_low8(v);
}

}  // namespace

Color8 lerp_color(Color8 before, Color8 after, float ratio, const SkyOptions& options) {
  const double r = ratio;
  const bool fl = options.float_color_lerp;
  return Color8{lerp_byte(before.r, after.r, r, fl), lerp_byte(before.g, after.g, r, fl),
                lerp_byte(before.b, after.b, r, fl), 0xFF};  // alpha forced to 0xFF
}

LightingState interpolate_lighting(const DayGroup& group, float t, const SkyOptions& options) {
  const std::optional<Bracket> br = bracket(group, t, options);
  if (!br) {
    // No keyframes: the fixed fallbacks (0x3E99999A, 0xFFFFFFFF, (0x3F000000, 0, 0x3F4CCCCD)).
    return LightingState{0.3f, Color8{255, 255, 255, 255}, Vec3{0.5f, 0.0f, 0.8f},
                         Color8{255, 255, 255, 255}};
  }
  const SkyTimeOfDay& b = group.sky_times[br->before];
  const SkyTimeOfDay& a = group.sky_times[br->after];
  const double r = br->ratio;

  LightingState out;
  // Item 1: (A − B)·r + B in double, stored as float.
  out.ambient_level = static_cast<float>(
      (static_cast<double>(a.amb_bright) - static_cast<double>(b.amb_bright)) * r +
      static_cast<double>(b.amb_bright));
  // Items 2 and 7: per-byte truncating lerp, alpha 0xFF.
  out.ambient_color = lerp_color(Color8::from_argb(b.amb_color), Color8::from_argb(a.amb_color),
                                 br->ratio, options);
  out.sun_color = lerp_color(Color8::from_argb(b.dir_color), Color8::from_argb(a.dir_color),
                             br->ratio, options);
  // Item 3: B + (A − B)·r, kept in double (not rounded).
  const double bright = static_cast<double>(b.dir_bright) +
                        (static_cast<double>(a.dir_bright) - static_cast<double>(b.dir_bright)) * r;
  // Item 4: the pitch in radians is stored as a float.
  const float pitch_rad = static_cast<float>(
      ((static_cast<double>(a.dir_pitch) - static_cast<double>(b.dir_pitch)) * r +
       static_cast<double>(b.dir_pitch)) *
      detail::kDegToRad);
  // Item 5: plain degree lerp, no wrap (350 → 10 sweeps back through 180).
  double dh = static_cast<double>(a.dir_heading) - static_cast<double>(b.dir_heading);
  if (options.shortest_arc_heading) {  // NON-RETAIL
    dh = std::fmod(dh, 360.0);
    if (dh > 180.0) dh -= 360.0;
    if (dh < -180.0) dh += 360.0;
  }
  const double heading_rad = (static_cast<double>(b.dir_heading) + dh * r) * detail::kDegToRad;
  // Item 6: left-to-right products in double, each component stored as float. |S| = bright.
  const double cp = std::cos(static_cast<double>(pitch_rad));
  out.sun.x = static_cast<float>(std::sin(heading_rad) * bright * cp);
  out.sun.y = static_cast<float>(std::cos(heading_rad) * bright * cp);
  out.sun.z = static_cast<float>(bright * std::sin(static_cast<double>(pitch_rad)));
  return out;
}

SunAngles sun_angles(const DayGroup& group, float t, const SkyOptions& options) {
  const std::optional<Bracket> br = bracket(group, t, options);
  if (!br) return SunAngles{90.0, std::atan2(0.8, 0.5) / detail::kDegToRad};
  const SkyTimeOfDay& b = group.sky_times[br->before];
  const SkyTimeOfDay& a = group.sky_times[br->after];
  const double r = br->ratio;
  double dh = static_cast<double>(a.dir_heading) - static_cast<double>(b.dir_heading);
  if (options.shortest_arc_heading) {
    dh = std::fmod(dh, 360.0);
    if (dh > 180.0) dh -= 360.0;
    if (dh < -180.0) dh += 360.0;
  }
  return SunAngles{static_cast<double>(b.dir_heading) + dh * r,
                   (static_cast<double>(a.dir_pitch) - static_cast<double>(b.dir_pitch)) * r +
                       static_cast<double>(b.dir_pitch)};
}

float object_ambient_intensity(float ambient_level, Vec3 sun) {
  // LScape::set_landscape_lighting, CellManager::ChangePosition (docs/sky.md "SkyClock"): the sum
  // in the order z, y, x, in double; 0.2 taken as a double literal ([uncertain] float or double; at
  // most 1 ulp of the float result).
  const double x = sun.x, y = sun.y, z = sun.z;
  return static_cast<float>(std::sqrt(z * z + y * y + x * x) * 0.2 +
                            static_cast<double>(ambient_level));
}

}  // namespace aclight
