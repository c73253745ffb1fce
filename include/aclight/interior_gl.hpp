// Interiors on the GPU (library aclight_gl): the interior program (shaders/interior.vert with
// shaders/d3d_lighting.glsl) drawing env-cell walls with their baked colour as the emissive and
// objects with their material, lit by the device's hardware lights. The parity tests' capture
// of its vertex stage is in gl_testing.hpp. docs/interior.md "GLSL".
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "aclight/d3d_lighting.hpp"
#include "aclight/export.hpp"
#include "aclight/gl_camera.hpp"
#include "aclight/gl_context.hpp"
#include "aclight/image.hpp"
#include "aclight/interior_cell.hpp"
#include "aclight/polygon.hpp"
#include "aclight/result.hpp"
#include "aclight/surface.hpp"

namespace aclight {

// One draw of the interior program.
struct InteriorDraw {
  std::span<const Vec3> positions;  // in the lights' frame (the model matrix is the identity)
  std::span<const Vec3> normals;
  // Baked static-light colours, one per vertex: the emissive of an env cell. Empty: an object,
  // whose emissive is material.emissive.
  std::span<const Rgba8> baked;
  std::span<const std::uint32_t> indices;  // triangles
  D3DMaterial material;                    // resolved sources (object_material or part material)
  Vec3 albedo{1.0f, 1.0f, 1.0f};           // multiplies the lit colour (1: none)
  HardwareLightingUbo lights;              // the device state for this draw
  // Texture stage 0, MODULATE(texture, lit colour): null for none. uvs: one per vertex. wrap:
  // TEXADDRESS_WRAP, else CLAMP; filters linear with linear mips (docs/assets.md).
  const RgbaImage* texture = nullptr;
  std::span<const Uv> uvs;
  bool wrap = true;
  // Blending, alpha test and depth writes (D3DPolyRender::SetSurface, surface_render_state);
  // the default is opaque.
  SurfaceRenderState surface;
  // Cull clockwise triangles (retail's D3DCULL_CCW seen through the y/z swap: front faces are
  // counter-clockwise in AC coordinates, docs/assets.md "Polygons and triangles").
  bool cull_back_faces = false;
};

// Draws `draws` in order (depth-tested, culling as each draw says) into a width × height image
// cleared to `clear`, rows top to bottom. Sizes: 1..16384.
ACLIGHT_API Result<RgbaImage> render_interior(GlContext& context,
                                              std::span<const InteriorDraw> draws,
                                              const Camera& camera, int width, int height,
                                              Color8 clear = Color8{0, 0, 0, 255});

// ---- Cells from the dats (docs/interior.md "Drawing cells") ----

struct CellViewOptions {
  // The enclosed-cell ambient, SetWorldAmbientLight(0.2, white) (CellManager::ChangePosition):
  // red only as decompiled (the default), every channel, or none (the bake alone).
  enum class Ambient : std::uint8_t { kRedOnly, kAllChannels, kNone };
  Ambient ambient = Ambient::kRedOnly;
  // The player's light (dynamic light 0, white, intensity 2.25, falloff 10) 2 above `player`;
  // it lights walls (minimize_envcell_lighting) and objects.
  bool player_light = true;
  Vec3 player;           // in landblock coordinates
  bool objects = true;   // draw the static objects (Setups and GfxObjs) of the cells
  bool textures = true;  // false: every textured subset drawn with a white texture
  Color8 clear{0, 0, 0, 255};
};

// What a frame drew.
struct CellFrameStats {
  std::size_t cells = 0, cell_subsets = 0, skipped_untextured = 0, objects = 0, object_subsets = 0;
  std::size_t static_lights = 0;  // in the static list (nearest 40 to the first cell's origin)
};

// Draws `cells` (of one landblock; the first is the one the viewer is in) and their static
// objects in landblock coordinates: cell subsets with their baked colour as the emissive
// (baked_cell_material), untextured subsets skipped (skipNoTexture), the dynamic lights through
// minimize_envcell_lighting; objects with object_material (luminous surfaces emissive) lit by
// minimize_object_lighting over the static lights of the drawn cells (converted into the
// landblock frame) and the dynamic list; textures MODULATE; blended subsets after opaque ones.
// Errors name the record that failed.
ACLIGHT_API Result<RgbaImage> render_interior_cells(GlContext& context, const AssetCache& cache,
                                                    std::span<const InteriorCell> cells,
                                                    const Camera& camera, int width, int height,
                                                    const CellViewOptions& options = {},
                                                    CellFrameStats* stats = nullptr);

}  // namespace aclight
