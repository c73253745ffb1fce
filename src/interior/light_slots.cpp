// The eight hardware light slots: Render::reset_active_lights_state, add_active_light and
// enable_active_lights, with the cached-slot rule (docs/interior.md "Slots").
#include "aclight/light_slots.hpp"

namespace aclight {

void HardwareLightSlots::reset() {
  previous_ = current_;
  current_.fill(std::nullopt);
}

int HardwareLightSlots::occupied() const {
  int n = 0;
  for (const auto& s : current_) n += s.has_value() ? 1 : 0;
  return n;
}

std::optional<int> HardwareLightSlots::add(SlotLight light) {
  int first_free = -1;
  for (int k = 0; k < kHardwareLightSlots; ++k) {
    if (!current_[k]) {
      first_free = k;
      break;
    }
  }
  // Every slot taken: the light is dropped without a word, whatever it held before.
  if (first_free < 0) return std::nullopt;
  for (int k = 0; k < kHardwareLightSlots; ++k) {
    if (previous_[k] && previous_[k]->light == light) {
      // Back into its previous slot, cached; an occupant (added earlier in this state, so not
      // cached there) moves to the first free slot and will be sent again.
      if (current_[k]) {
        current_[first_free] = SlotEntry{current_[k]->light, false};
      }
      current_[k] = SlotEntry{light, true};
      return k;
    }
  }
  current_[first_free] = SlotEntry{light, false};
  return first_free;
}

SlotActions HardwareLightSlots::enable() const {
  SlotActions a{};
  for (int k = 0; k < kHardwareLightSlots; ++k) {
    if (!current_[k]) {
      a[k] = SlotAction::kDisable;
    } else if (current_[k]->cached && light_caching) {
      a[k] = SlotAction::kEnableCached;
    } else {
      a[k] = SlotAction::kSetAndEnable;
    }
  }
  return a;
}

}  // namespace aclight
