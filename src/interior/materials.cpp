// The material colour sources of retail draws, resolved to one D3DMaterial (docs/interior.md
// "Materials"): an ordinary object, and a static-baked env-cell vertex whose baked colour is
// the emissive (D3DPolyRender::RenderMeshSubset).
#include "aclight/d3d_lighting.hpp"
#include "lighting/lighting_detail.hpp"

namespace aclight {

D3DMaterial object_material(float luminosity, float translucency) {
  D3DMaterial m;
  m.emissive = Vec3{luminosity, luminosity, luminosity};  // SetLuminositySimple: Emissive.rgb
  m.alpha = 1.0f - translucency;                          // SetTranslucencySimple: 1 − t
  return m;
}

D3DMaterial baked_cell_material(Rgba8 baked, const D3DMaterial& part) {
  using detail::byte_to_float;
  D3DMaterial m = part;  // diffuse and ambient: the part's, or diffuseVal = 1.0
  m.emissive = Vec3{byte_to_float(baked.r), byte_to_float(baked.g), byte_to_float(baked.b)};
  return m;
}

}  // namespace aclight
