// SkyDesc::GetWorldFog (docs/gpu.md "Fog").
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

namespace aclight {

FogState held_fog(const DayGroup& group, float t, const SkyOptions& options) {
  if (std::optional<FogState> f = interpolate_fog(group, t, options)) return *f;
  // LScape::UseTime leaves the device's fog as the last GetWorldFog set it. Walk back from the
  // bracket at t, one bracket at a time (wrapping over midnight within this group), to the last
  // one whose keyframes both flag fog; its last value is that of its end keyframe.
  FogState held;  // the device's cached defaults (SetDefaultDeviceStates): white, 0..1000
  held.max = 1000.0f;
  const std::optional<Bracket> br = bracket(group, t, options);
  if (!br) return held;
  const std::size_t n = group.sky_times.size();
  for (std::size_t k = 1; k <= n; ++k) {
    const std::size_t j = (br->before + n - k % n) % n;
    const SkyTimeOfDay& b = group.sky_times[j];
    const SkyTimeOfDay& a = group.sky_times[j + 1 == n ? 0 : j + 1];
    if (b.world_fog == 0 || a.world_fog == 0) continue;
    held.min = a.min_world_fog;
    held.max = a.max_world_fog;
    held.color = Color8::from_argb(a.world_fog_color);
    held.color.a = 0xFF;
    return held;
  }
  return held;
}

}  // namespace aclight
