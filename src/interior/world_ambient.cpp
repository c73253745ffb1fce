// SmartBox::SetWorldAmbientLight with the red-only switch, and the D3DRS_AMBIENT bytes it ends
// in (docs/interior.md "Ambient").
#include "aclight/d3d_lighting.hpp"
#include "lighting/lighting_detail.hpp"

namespace aclight {

Color8 set_world_ambient_light(float intensity, Color8 color, bool red_only) {
  using detail::byte_to_float;
  using lighting_detail::quantise_ambient;
  // rgb = SetColor32(colour); rgb.r ×= intensity (and g, b too when the switch is off), each
  // product in double stored to float.
  float v[3] = {byte_to_float(color.r), byte_to_float(color.g), byte_to_float(color.b)};
  for (int c = 0; c < 3; ++c) {
    if (c == 0 || !red_only) {
      v[c] = static_cast<float>(static_cast<double>(v[c]) * static_cast<double>(intensity));
    }
  }
  // UpdateLightsInternal: × ambientBoostFactor (1.0), then q() per channel; alpha 255.
  return Color8{quantise_ambient(v[0]), quantise_ambient(v[1]), quantise_ambient(v[2]), 255};
}

Color8 enclosed_cell_ambient(bool red_only) {
  // CellManager::ChangePosition for a cell that is neither outdoors nor seen_outside.
  return set_world_ambient_light(kEnclosedCellAmbient, Color8::from_argb(0xFFFFFFFFu), red_only);
}

}  // namespace aclight
