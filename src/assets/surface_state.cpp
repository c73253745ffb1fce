// The Direct3D state the retail client sets per surface (docs/assets.md "Drawing a Surface"),
// D3DPolyRender::SetSurface. With t = type | GOURAUD, in this order:
//   a. ALPHA (0x100), or the caller's override: blend SRCALPHA, then ONE if ADDITIVE else
//      INVSRCALPHA;
//   b. else INVALPHA (0x200): INVSRCALPHA, then ONE if ADDITIVE else SRCALPHA;
//   c. else ADDITIVE (0x10000): ONE, ONE;
//   d. else no blending (ONE, ZERO);
//   e. then CLIPMAP (0x4): blending on (ONE, INVSRCALPHA unless a-c chose factors) and the alpha
//      test GREATEREQUAL 100 for a palette-combined texture, 200 for any other;
//   f. then TRANSLUCENT (0x10): blending on; if a-c chose nothing, or the alpha test is on, or
//      the client's skipChk global is set: SRCALPHA, INVSRCALPHA and the alpha test off.
// Depth writes stay on where the alpha test is on or blending is off. Vertex alpha is
// trunc((1 − translucency)·255) for translucent surfaces, fog alpha is off for additive ones,
// and luminosity > 0 becomes the material's emissive colour for the draw. The surface's
// diffuse value reaches no Direct3D state (SetSurface stores it where nothing reads it).
#include "aclight/surface.hpp"

namespace aclight {

SurfaceRenderState surface_render_state(std::uint32_t type, float translucency, float luminosity,
                                        SurfaceColorSource source,
                                        const SurfaceStateSwitches& switches) {
  using B = BlendFactor;
  SurfaceRenderState s;
  const std::uint32_t t = type | kSurfaceGouraud;
  s.type = t;
  s.color_source = source;
  const bool additive = (t & kSurfaceAdditive) != 0;
  if ((t & kSurfaceAlpha) || switches.clipmap_override) {  // a
    s.blend = true;
    s.src_blend = B::kSrcAlpha;
    s.dst_blend = additive ? B::kOne : B::kInvSrcAlpha;
  } else if (t & kSurfaceInvAlpha) {  // b
    s.blend = true;
    s.src_blend = B::kInvSrcAlpha;
    s.dst_blend = additive ? B::kOne : B::kSrcAlpha;
  } else if (additive) {  // c
    s.blend = true;
    s.src_blend = B::kOne;
    s.dst_blend = B::kOne;
  } else {  // d
    s.blend = false;
    s.src_blend = B::kOne;
    s.dst_blend = B::kZero;
  }
  const bool chosen = s.blend;     // whether a-c picked blend factors
  if (t & kSurfaceBase1ClipMap) {  // e
    if (!chosen) {
      s.src_blend = B::kOne;
      s.dst_blend = B::kInvSrcAlpha;
    }
    s.blend = true;
    s.alpha_test = true;
    s.alpha_ref = source == SurfaceColorSource::kPaletteTexture ? 100 : 200;
  }
  if (t & kSurfaceTranslucent) {  // f
    if (!chosen || s.alpha_test || switches.skip_chk) {
      s.src_blend = B::kSrcAlpha;
      s.dst_blend = B::kInvSrcAlpha;
      s.alpha_test = false;
      s.alpha_ref = 0;
    }
    s.blend = true;
  }
  s.depth_write = s.alpha_test || !s.blend;
  s.fog_alpha = !additive;
  s.vertex_alpha = (t & kSurfaceTranslucent) ? translucency_alpha(translucency) : 255;
  s.emissive = luminosity > 0.0f;
  s.luminosity = luminosity;
  return s;
}

SurfaceRenderState surface_render_state(const LoadedSurface& loaded,
                                        const SurfaceStateSwitches& switches) {
  const SurfaceColorSource source = !loaded.textured         ? SurfaceColorSource::kSolidColor
                                    : loaded.palette_texture ? SurfaceColorSource::kPaletteTexture
                                                             : SurfaceColorSource::kTexture;
  return surface_render_state(loaded.surface.type, loaded.surface.translucency,
                              loaded.surface.luminosity, source, switches);
}

}  // namespace aclight
