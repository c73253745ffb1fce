// The outdoor object light set and the per-subset material (docs/gpu.md "Objects"):
// useSunlightSet(1) with PrimD3DRender::UpdateLightsInternal's sun and ambient, and the material
// CPhysicsPart::Draw and D3DPolyRender::RenderMeshSubset / SetSurface give each subset.
#include <algorithm>
#include <cmath>

#include "aclight/gl_object_lighting.hpp"
#include "common/colour.hpp"

namespace aclight {

D3DLightingState outdoor_object_lighting(const AtmosphereSnapshot& snapshot, bool red_only) {
  D3DLightingState state;
  state.ambient = set_world_ambient_light(snapshot.object_ambient_intensity,
                                          snapshot.object_ambient_color, red_only);
  const Vec3 s = snapshot.sun;
  if (std::fabs(s.x) >= 0.0002f || std::fabs(s.y) >= 0.0002f || std::fabs(s.z) >= 0.0002f) {
    // m = sqrt(Sy² + Sz² + Sx²) in double; Diffuse = float(sunlight_color × m), the colour the
    // client's byte → float of dir_color.
    const double sx = s.x, sy = s.y, sz = s.z;
    const double m = std::sqrt(sy * sy + sz * sz + sx * sx);
    const Color8 c = snapshot.dir_color_raw;
    HardwareLight sun;
    sun.type = D3DLightType::kDirectional;
    using detail::byte_to_float;
    sun.diffuse = Vec3{static_cast<float>(static_cast<double>(byte_to_float(c.r)) * m),
                       static_cast<float>(static_cast<double>(byte_to_float(c.g)) * m),
                       static_cast<float>(static_cast<double>(byte_to_float(c.b)) * m)};
    sun.direction = Vec3{-s.x, -s.y, -s.z};  // from the sun toward the scene
    state.lights[0] = sun;
  }
  return state;
}

SubsetMaterial subset_material(const ObjectDraw& draw, const LoadedSurface& loaded) {
  SubsetMaterial out;
  const Surface& surf = loaded.surface;
  const bool part_material = draw.luminosity || draw.diffuse || draw.translucency;
  // CPhysicsPart::SetTranslucency: the part's surfaces take the part's translucency, never below
  // their own (translucencyOriginal).
  std::uint32_t type = surf.type;
  float translucency = (surf.type & kSurfaceTranslucent) != 0 ? surf.translucency : 0.0f;
  if (draw.translucency) {
    translucency = std::max(translucency, *draw.translucency);
    if (translucency > kSurfaceTranslucencyThreshold) type |= kSurfaceTranslucent;
  }
  SurfaceColorSource source = SurfaceColorSource::kSolidColor;
  if (loaded.textured) {
    source =
        loaded.palette_texture ? SurfaceColorSource::kPaletteTexture : SurfaceColorSource::kTexture;
  }
  out.state = surface_render_state(type, translucency, surf.luminosity, source);
  D3DMaterial& m = out.material;
  if (part_material) {
    // The part's private CMaterial: diffuse = SetDiffusion's value, emissive = SetLuminosity's,
    // all alphas 1 − t (the diffuse and ambient sources are MATERIAL).
    const float d = draw.diffuse.value_or(1.0f);
    const float e = draw.luminosity.value_or(0.0f);
    m.diffuse = Vec3{d, d, d};
    m.emissive = Vec3{e, e, e};
    m.alpha = 1.0f - translucency;
  } else {
    // No material: the white vertex colour (COLOR1) with the surface translucency in alpha.
    m.alpha = static_cast<float>(out.state.vertex_alpha) / 255.0f;
  }
  // RenderMeshSubset: a luminous surface's emissive is its luminosity for the draw.
  if (surf.luminosity > 0.0f) m.emissive = Vec3{surf.luminosity, surf.luminosity, surf.luminosity};
  out.deferred = (type & (kSurfaceAlpha | kSurfaceInvAlpha | kSurfaceAdditive |
                          kSurfaceBase1ClipMap | kSurfaceTranslucent)) != 0;
  return out;
}

ObjectDraw object_draw(const ScenePart& part, float origin_x, float origin_y) {
  ObjectDraw d;
  d.gfx_id = part.gfx_id;
  d.frame = part.frame;
  d.frame.origin.x -= origin_x;
  d.frame.origin.y -= origin_y;
  d.scale = part.scale;
  return d;
}

}  // namespace aclight
