// The object-sun caching quirk: outdoors the sun takes hardware slot 0 in every light set, and
// enable_active_lights skips SetLight for a light back in the slot it held in the previous
// set, so the device keeps the sun of the last SetLight: outdoor objects are lit by the sun of
// the last light-set change (an indoor or portal view evicting it), not by the current one.
// SunCache reproduces that on top of HardwareLightSlots. Off by default (clients, and
// `aclight render`, normally want the current sun); on for retail's exact behaviour.
// docs/interior.md "The object-sun cache".
#pragma once

#include <optional>

#include "aclight/export.hpp"
#include "aclight/light_slots.hpp"
#include "aclight/lighting.hpp"

namespace aclight {

class ACLIGHT_API SunCache {
 public:
  explicit SunCache(bool enabled = false) : enabled_(enabled) {}
  bool enabled() const { return enabled_; }

  // One outdoor light set (useSunlightSet(1)). `built` is this frame's object lighting
  // (make_frame_lighting with the retail-object model). Returns the lighting outdoor objects
  // get: `built` with its sun direction and colour replaced by those the device holds, i.e.
  // the sun of the last SetLight. With the cache disabled, `built` unchanged. The ambient is a
  // render state, set every frame, and is never stale.
  FrameLighting outdoor_light_set(const FrameLighting& built);
  // A light set in which the sun does not hold slot 0 (any object or cell drawn indoors or
  // through a portal after useSunlightSet(0), or the creature-mode renderer): the next outdoor
  // set sends the sun again.
  void other_light_set();

  // Whether the last outdoor_light_set sent the sun (SetLight) rather than reusing the slot.
  bool last_sent() const { return last_sent_; }

 private:
  bool enabled_;
  bool last_sent_ = false;
  HardwareLightSlots slots_;
  std::optional<FrameLighting> device_sun_;  // sun and sun_rgb as last sent
};

}  // namespace aclight
