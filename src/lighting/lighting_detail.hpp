// Private helpers shared by the lighting sources (not part of the public API).
#pragma once

#include <cmath>
#include <cstdint>

#include "aclight/lighting.hpp"
#include "common/colour.hpp"

namespace aclight::lighting_detail {

// D3DRS_AMBIENT quantisation (PrimD3DRender::UpdateLightsInternal, docs/lighting.md): 255 if
// v >= 1; trunc(v·255 + 0.5), i.e. round half up, if 0 < v < 1; 0 otherwise (NaN included).
// Evaluated in double (x87).
inline std::uint8_t quantise_ambient(float v) {
  if (v >= 1.0f) return 255;
  if (v > 0.0f)
    return static_cast<std::uint8_t>(static_cast<int>(static_cast<double>(v) * 255.0 + 0.5));
  return 0;
}

// The older clients' cell ambient amb_color/255 · amb_bright (common/colour.hpp).
inline Rgb legacy_cell_ambient(const LightingState& s) {
  const Vec3 c = detail::scale_color(s.ambient_color, s.ambient_level);
  return Rgb{c.x, c.y, c.z};
}

}  // namespace aclight::lighting_detail
