// SkyDesc::GetWorldFog, spec retail-behaviour §2.6.
#include "aclight/sky.hpp"

namespace aclight {

std::optional<FogState> interpolate_fog(const DayGroup& group, float t, const SkyOptions& options) {
  const std::optional<Bracket> br = bracket(group, t, options);
  if (!br) return std::nullopt;
  const SkyTimeOfDay& b = group.sky_times[br->before];
  const SkyTimeOfDay& a = group.sky_times[br->after];
  // Both bracketing keyframes must enable fog; otherwise the outputs are left untouched.
  if (b.world_fog == 0 || a.world_fog == 0) return std::nullopt;
  const double r = br->ratio;
  FogState out;
  out.enabled = true;
  out.min = static_cast<float>(
      (static_cast<double>(a.min_world_fog) - static_cast<double>(b.min_world_fog)) * r +
      static_cast<double>(b.min_world_fog));
  out.max = static_cast<float>(
      (static_cast<double>(a.max_world_fog) - static_cast<double>(b.max_world_fog)) * r +
      static_cast<double>(b.max_world_fog));
  out.color = lerp_color(Color8::from_argb(b.world_fog_color), Color8::from_argb(a.world_fog_color),
                         br->ratio, options);
  return out;
}

}  // namespace aclight
