// HardwareLightDevice: what IDirect3DDevice9 keeps per light slot between SetLight calls, so a
// cached slot lights with whatever was last sent to it (docs/interior.md "Slots").
#include "aclight/light_slots.hpp"

namespace aclight {

void HardwareLightDevice::apply(const HardwareLightSlots& slots, const SlotActions& actions,
                                const LightFor& light_for) {
  for (int k = 0; k < kHardwareLightSlots; ++k) {
    switch (actions[k]) {
      case SlotAction::kDisable:
        enabled_[k] = false;
        break;
      case SlotAction::kEnableCached:
        enabled_[k] = true;  // no SetLight: the slot keeps its stored light
        break;
      case SlotAction::kSetAndEnable:
        if (slots.current()[k]) stored_[k] = light_for(slots.current()[k]->light);
        enabled_[k] = true;
        break;
    }
  }
}

std::array<std::optional<HardwareLight>, kHardwareLightSlots> HardwareLightDevice::enabled_lights()
    const {
  std::array<std::optional<HardwareLight>, kHardwareLightSlots> out{};
  for (int k = 0; k < kHardwareLightSlots; ++k) {
    if (enabled_[k]) out[k] = stored_[k];  // enabled but never set: D3D's default (none here)
  }
  return out;
}

D3DLightingState HardwareLightDevice::state(Color8 ambient) const {
  D3DLightingState s;
  s.ambient = ambient;
  s.lights = enabled_lights();
  return s;
}

}  // namespace aclight
