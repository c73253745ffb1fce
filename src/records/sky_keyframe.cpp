// SkyTimeOfDay -> SkyKeyframe (docs/architecture.md "Public headers"): both the raw colours with
// their brightness scalars and the pre-multiplied compatibility colours.
#include "aclight/region.hpp"
#include "common/colour.hpp"

namespace aclight {

SkyKeyframe convert_time_of_day(const SkyTimeOfDay& tod) {
  SkyKeyframe k;
  k.begin = tod.begin;
  k.dir_bright = tod.dir_bright;
  k.dir_heading = tod.dir_heading;
  k.dir_pitch = tod.dir_pitch;
  k.dir_color_raw = Color8::from_argb(tod.dir_color);
  k.amb_bright = tod.amb_bright;
  k.amb_color_raw = Color8::from_argb(tod.amb_color);
  // channel / 255 * bright, in that order (RGBColor::SetColor32, then the scalar).
  k.sun_color = detail::scale_color(k.dir_color_raw, tod.dir_bright);
  k.ambient_color = detail::scale_color(k.amb_color_raw, tod.amb_bright);
  k.min_world_fog = tod.min_world_fog;
  k.max_world_fog = tod.max_world_fog;
  k.world_fog_color = Color8::from_argb(tod.world_fog_color);
  k.world_fog = tod.world_fog != 0;
  return k;
}

}  // namespace aclight
