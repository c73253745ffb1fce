// SunCache: the object-sun caching quirk reproduced with the slot model itself (the sun in slot
// 0 of every outdoor light set, SetLight skipped while it stays there; docs/interior.md
// "The object-sun cache").
#include "aclight/sun_cache.hpp"

namespace aclight {

FrameLighting SunCache::outdoor_light_set(const FrameLighting& built) {
  const SlotActions actions = use_sunlight_set(slots_);
  last_sent_ = actions[0] == SlotAction::kSetAndEnable;
  if (last_sent_ || !device_sun_) {
    device_sun_ = built;
    last_sent_ = true;
  }
  if (!enabled_) return built;
  FrameLighting out = built;
  out.sun = device_sun_->sun;
  out.sun_rgb = device_sun_->sun_rgb;
  return out;
}

void SunCache::other_light_set() {
  // Any set without the sun in slot 0: modelled as a reset with no light added.
  slots_.reset();
}

}  // namespace aclight
