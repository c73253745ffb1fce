// Private helpers shared by the lighting sources (not part of the public API).
#pragma once

#include <cmath>
#include <cstdint>

#include "aclight/lighting.hpp"
#include "common/colour.hpp"

namespace aclight::lighting_detail {

// The older clients' cell ambient amb_color/255 · amb_bright (common/colour.hpp).
inline Rgb legacy_cell_ambient(const LightingState& s) {
  const Vec3 c = detail::scale_color(s.ambient_color, s.ambient_level);
  return Rgb{c.x, c.y, c.z};
}

}  // namespace aclight::lighting_detail
