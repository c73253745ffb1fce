// Server "environs" overrides: CPlayerSystem::Handle_Admin__Environs (docs/sky.md "SkyClock").
#include "aclight/sky.hpp"

namespace aclight {

std::optional<EnvironsOverride> environs_option(int option) {
  // fog_min is 0 for every option; colours are 0xAARRGGBB, fog_max in world units.
  switch (option) {
    case 1:
      return EnvironsOverride{0.4f, 0x64960000u, 0x64960000u, 0.0f, 50.0f, false};
    case 2:
      return EnvironsOverride{0.3f, 0x64320096u, 0x64320096u, 0.0f, 50.0f, false};
    case 3:
      return EnvironsOverride{0.4f, 0x64646464u, 0x64646464u, 0.0f, 30.0f, false};
    case 4:
      return EnvironsOverride{0.3f, 0x641E6400u, 0x641E6400u, 0.0f, 50.0f, false};
    case 5:
      return EnvironsOverride{0.8f, 0x64969696u, 0x64000000u, 0.0f, 40.0f, false};
    case 6:
      return EnvironsOverride{0.8f, 0x64969696u, 0x64000000u, 0.0f, 40.0f, true};
    case 9999:
      return EnvironsOverride{0.4f, 0x32646464u, 0x64646464u, 0.0f, 30.0f, false};
    default:
      return std::nullopt;
  }
}

}  // namespace aclight
