// The lighting half of the object renderer (library aclight_gl; docs/gpu.md "Objects"): the
// device lights of an outdoor object and the D3D material and surface state of each subset
// draw. Apart from gl_objects.hpp because it includes d3d_lighting.hpp (see there).
#pragma once

#include "aclight/d3d_lighting.hpp"
#include "aclight/export.hpp"
#include "aclight/gl_objects.hpp"
#include "aclight/sky.hpp"
#include "aclight/surface.hpp"

namespace aclight {

// The device lighting of an outdoor object (useSunlightSet(1), PrimD3DRender::UpdateLightsInternal,
// SmartBox::SetWorldAmbientLight): D3DRS_AMBIENT = set_world_ambient_light(object ambient
// intensity, colour) and slot 0 the directional sun, Diffuse = float(dir_color/255 · |S|),
// Direction = −S (the way the light travels), when some |S_i| ≥ 0.0002; no other light.
ACLIGHT_API D3DLightingState outdoor_object_lighting(const AtmosphereSnapshot& snapshot,
                                                     bool red_only_ambient = true);

// The D3D material of one subset draw and the surface state it is drawn with (docs/gpu.md
// "Objects"): the part material (or the default one: Md = Ma = 1, alpha = the vertex alpha), the
// surface's luminosity as the emissive when > 0, the part translucency raising the surface's.
struct SubsetMaterial {
  D3DMaterial material;
  SurfaceRenderState state;
  bool deferred = false;  // drawn in the alpha list (type & 0x10314, s_AlphaDelayMask = 14)
};
ACLIGHT_API SubsetMaterial subset_material(const ObjectDraw& draw, const LoadedSurface& surface);

}  // namespace aclight
