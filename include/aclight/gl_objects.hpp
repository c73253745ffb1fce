// Objects and sky objects on the GPU (library aclight_gl; docs/gpu.md "Objects", "Sky pass"):
// GfxObj meshes (fan triangles per surface, D3DPolyRender::ConstructMesh; docs/assets.md "Polygons
// and triangles") with their Surfaces and decoded textures, lit as retail lights outdoor objects
// (D3D fixed function: the sun in slot 0 and the quantised world ambient, material emissive =
// luminosity, NORMALIZENORMALS), texture stage MODULATE, the per-surface blend and alpha-test table
// of D3DPolyRender::SetSurface, back-face culling with counter-clockwise front faces, radial vertex
// fog. The terrain renderer calls these in retail's order (SceneDrawList in gl_renderer.hpp).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "aclight/export.hpp"
#include "aclight/gl_camera.hpp"
#include "aclight/gl_context.hpp"
#include "aclight/result.hpp"
#include "aclight/scene_objects.hpp"
#include "aclight/scene_sky.hpp"

namespace aclight {

// Declared here only: asset_cache.hpp (with setup.hpp) and d3d_lighting.hpp (with
// static_light.hpp) both define a LightType and a LightInfo, so no file may include both; the
// lighting half of the object renderer is in gl_object_lighting.hpp.
class AssetCache;
struct HardwareLightingUbo;

// One GfxObj drawn once: its frame and mesh scale in scene coordinates, and the part material
// that SetLuminosity, SetDiffusion and SetTranslucency give it (unset: the default material).
struct ObjectDraw {
  std::uint32_t gfx_id = 0;
  Frame frame;
  Vec3 scale{1.0f, 1.0f, 1.0f};
  std::optional<float> luminosity;    // material emissive (lum, lum, lum)
  std::optional<float> diffuse;       // material diffuse (d, d, d)
  std::optional<float> translucency;  // material alpha 1 − t; surfaces raised to at least t
  Uv uv_offset;                       // texture scroll (SetTextureVelocity)
};

// Meshes uploaded once (by GfxObj id), then drawn into the current framebuffer.
class ACLIGHT_API ObjectRenderer {
 public:
  static Result<std::unique_ptr<ObjectRenderer>> create(GlContext& context);
  ~ObjectRenderer();
  // Triangulates GfxObj `gfx_id` and uploads it with its surfaces' textures (once per id). A
  // subset whose Surface fails to load is an error naming the ids.
  Status load(const AssetCache& assets, std::uint32_t gfx_id);
  bool loaded(std::uint32_t gfx_id) const;
  std::size_t triangle_count(std::uint32_t gfx_id) const;

  struct Pass {
    Camera camera;
    const HardwareLightingUbo* lights = nullptr;  // the device's ambient and lights (required)
    bool fog = false;  // FOGENABLE for this pass (additive surfaces are never fogged)
    // The sky pass (GameSky::Draw): depth test ALWAYS, no depth writes, far plane × far_scale,
    // every subset in order (nothing deferred). Otherwise the scene's depth test (LESS), opaque
    // subsets first and the alpha list after them, far to near.
    bool sky = false;
    float far_scale = kSkyFarScale;
    // Sky pass only: draw only where the depth buffer still holds the clear value (fragments at
    // depth 1 through glDepthRange(1, 1), test LEQUAL). After opaque geometry that wrote depth this
    // gives the pixels of drawing the sky first with ALWAYS and the opaque geometry over it,
    // without shading the sky under the terrain (docs/gpu.md "Frame rate").
    bool only_uncovered = false;
  };
  // Draws into the framebuffer that is bound, with SceneLighting (fog) at binding point 0 as the
  // terrain renderer binds it. Every id must be loaded.
  Status draw(std::span<const ObjectDraw> draws, const Pass& pass);

  struct Impl;  // private to src/gpu

 private:
  ObjectRenderer();
  std::unique_ptr<Impl> impl_;
};

// The sky objects of one frame as draws in scene coordinates: GameSkyObjects' live objects
// (after use_time and update_position) of each pass, each expanded to its parts (a Setup sky
// object through object_parts), placed at the viewer's landblock (block_x, block_y) less the
// scene origin, with the sticky luminosity, diffuse and translucency and the UV scroll at `now`.
// Hidden objects (translucency 1) are left out.
struct SkyDraws {
  SkyPass before, after;
  std::vector<ObjectDraw> before_draws, after_draws;
};
ACLIGHT_API Result<SkyDraws> sky_draws(const GameSkyObjects& sky, const AssetCache& assets,
                                       const SkyPassContext& context, int viewer_block_x,
                                       int viewer_block_y, float scene_origin_x,
                                       float scene_origin_y, double now);

// ScenePart → ObjectDraw with the frame moved by (−origin_x, −origin_y, 0) (world → scene).
ACLIGHT_API ObjectDraw object_draw(const ScenePart& part, float origin_x, float origin_y);

}  // namespace aclight
