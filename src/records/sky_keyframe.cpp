// SkyTimeOfDay -> SkyKeyframe (DESIGN.md "Names"): both the raw colours with their brightness
// scalars and the pre-multiplied compatibility colours.
#include "aclight/region.hpp"

namespace aclight {

namespace {
// channel / 255 * bright, in that order: the byte is scaled by the retail factor float(1/255)
// (spec retail-behaviour §0.2, SmartBox RGBColor::SetColor32) and then by the scalar.
Vec3 premultiply(Color8 c, float bright) {
  return Vec3{static_cast<float>(c.r) * kByteToFloat * bright,
              static_cast<float>(c.g) * kByteToFloat * bright,
              static_cast<float>(c.b) * kByteToFloat * bright};
}
}  // namespace

SkyKeyframe convert_time_of_day(const SkyTimeOfDay& tod) {
  SkyKeyframe k;
  k.begin = tod.begin;
  k.dir_bright = tod.dir_bright;
  k.dir_heading = tod.dir_heading;
  k.dir_pitch = tod.dir_pitch;
  k.dir_color_raw = Color8::from_argb(tod.dir_color);
  k.amb_bright = tod.amb_bright;
  k.amb_color_raw = Color8::from_argb(tod.amb_color);
  k.sun_color = premultiply(k.dir_color_raw, tod.dir_bright);
  k.ambient_color = premultiply(k.amb_color_raw, tod.amb_bright);
  k.min_world_fog = tod.min_world_fog;
  k.max_world_fog = tod.max_world_fog;
  k.world_fog_color = Color8::from_argb(tod.world_fog_color);
  k.world_fog = tod.world_fog != 0;
  return k;
}

}  // namespace aclight
