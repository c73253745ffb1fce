// snapshot_at under the player's and the server's settings (docs/sky.md "snapshot_at"): the state
// SkyClock settles in with an environs override (CPlayerSystem::Handle_Admin__Environs, the T >= 1
// branch of LScape::UseTime), always-daylight (LScape::SetDay, LScape::set_landscape_lighting) and
// an enclosed cell (CellManager::ChangePosition).
#include <string>

#include "aclight/sky.hpp"

namespace aclight {

namespace {

// Whether any bracket of the group has both keyframes flagging fog (GetWorldFog succeeds there).
bool group_defines_fog(const DayGroup& group) {
  const std::size_t n = group.sky_times.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (group.sky_times[i].world_fog != 0 && group.sky_times[(i + 1) % n].world_fog != 0) {
      return true;
    }
  }
  return false;
}

}  // namespace

Result<AtmosphereSnapshot> snapshot_at(const Region& region, const Moment& moment,
                                       const SnapshotSettings& settings,
                                       const SkyOptions& options) {
  std::optional<EnvironsOverride> environs;
  if (settings.environs != 0) {
    environs = environs_option(settings.environs);
    if (!environs) {
      const bool sounds = settings.environs >= 101 && settings.environs <= 124;
      return Error{ErrorCode::kBadValue,
                   "environs option " + std::to_string(settings.environs) +
                       (sounds ? " changes sounds only, not the lighting"
                               : " is not an option of CPlayerSystem::Handle_Admin__Environs") +
                       " (lighting options: 1-6, 9999; 0: none)"};
    }
  }
  ACLIGHT_TRY_ASSIGN(AtmosphereSnapshot s, snapshot_at(region, moment, options));
  const DayGroup& group = region.sky->day_groups[static_cast<std::size_t>(s.day_group)];

  if (environs) {
    // LScape::UseTime, m_override_transition >= 1: the override's level and colour verbatim (its
    // alpha byte kept), after the 0.2 minimum; the sun is the keyframes'.
    const LightingState lit{environs->ambient_level, Color8::from_argb(environs->ambient_color),
                            s.sun, s.dir_color_raw};
    set_snapshot_lighting(s, s.ambient_level_raw, lit);
    // The fog tick: GetWorldFog's value replaced by the override's. Where GetWorldFog fails the
    // device keeps the last fog set, which was the override's once any bracket set it.
    if (s.fog.enabled || group_defines_fog(group)) {
      s.fog.min = environs->fog_min;
      s.fog.max = environs->fog_max;
      s.fog.color = Color8::from_argb(environs->fog_color);
    }
  }
  if (settings.always_daylight) {
    // LScape::set_landscape_lighting with m_fAlwaysDaylight: GetLighting(0.5) of the present group
    // overwrites level, colour, sun and sun colour (any override blend too), then the minimum.
    LightingState noon = interpolate_lighting(group, 0.5f, options);
    const float raw = noon.ambient_level;
    if (noon.ambient_level < kMinAmbientLevel) noon.ambient_level = kMinAmbientLevel;
    set_snapshot_lighting(s, raw, noon);
    s.t = 0.5f;
  }
  if (settings.enclosed_cell) {
    // CellManager::ChangePosition into a cell neither outdoor nor seen_outside:
    // SetWorldAmbientLight(0.2f, 0xFFFFFFFF).
    s.object_ambient_intensity = 0.2f;
    s.object_ambient_color = Color8{255, 255, 255, 255};
  }
  return s;
}

}  // namespace aclight
