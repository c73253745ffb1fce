// The terrain renderer of aclight_gl (docs/gpu.md): terrain meshes built by terrain.hpp, drawn
// with the shaders of shaders/ into an offscreen framebuffer and read back as images. Every frame
// is lit from an AtmosphereSnapshot through SceneLightingUbo, so the GPU gives the CPU
// reference's numbers.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "aclight/export.hpp"
#include "aclight/gl_camera.hpp"
#include "aclight/gl_context.hpp"
#include "aclight/gl_objects.hpp"
#include "aclight/image.hpp"
#include "aclight/land_surf_cache.hpp"
#include "aclight/landblock.hpp"
#include "aclight/lighting.hpp"
#include "aclight/result.hpp"
#include "aclight/scene_lod.hpp"
#include "aclight/sky.hpp"
#include "aclight/terrain.hpp"
#include "aclight/ubo.hpp"

namespace aclight {

// Several landblocks drawn together. Each block keeps its own vertices and vertex normals, so
// block-edge vertices have retail's one-sided normals (CLandBlockStruct::calc_lighting,
// docs/terrain.md "Vertex normals").
struct TerrainScene {
  std::vector<TerrainBlock> blocks;
  // World position of the scene origin: the SW corner of the south-westmost block. Vertex
  // positions are uploaded relative to it (small numbers, exact in float).
  float origin_x = 0.0f, origin_y = 0.0f;
  Bounds3 bounds;  // scene-relative, over every vertex
  LodMode lod = LodMode::kFull;
  int viewer_block_x = -1, viewer_block_y = -1;  // kRetail: the block the rings centre on
  // Per block, per cell (index cy + cx * side_cell_count, the order of sw_to_ne_cut), the cell's
  // palette code at the block's LOD (CLandBlockStruct::GetCellRotation; size nibble 4 in the LOD
  // rings): the key of its terrain texture (docs/terrain-texture.md "Drawing").
  std::vector<std::vector<std::uint32_t>> cell_pcodes;
};
// Full-resolution blocks (poly size 1) for each landblock, with `height_table`.
ACLIGHT_API TerrainScene make_terrain_scene(std::span<const Landblock> blocks,
                                            std::span<const float, 256> height_table);
// Each landblock generated as retail generates it for a viewer in block (vx, vy)
// (lod_orient: the LOD rings with TransAdjust seams, each block lit from its own, coarse, normals),
// or at full resolution under LodMode::kFull. Under kRetail, blocks outside the 11 × 11 window
// are left out, as retail has them unloaded.
ACLIGHT_API TerrainScene make_terrain_scene(std::span<const Landblock> blocks,
                                            std::span<const float, 256> height_table, LodMode mode,
                                            int viewer_block_x, int viewer_block_y);

// kRetail: each cell's TexMerge texture (TerrainRenderer::upload_textures), stage 0 MODULATE with
// the vertex colour (D3DPolyRender::SetSurface; docs/terrain-texture.md "Drawing").
enum class AlbedoMode : std::uint8_t { kPalette, kWhite, kRetail };
// A flat albedo per terrain type (bits 2–6 of the terrain word; docs/terrain.md): greens for
// grass, browns for dirt, greys for rock, blues for water, white for snow. Not retail textures.
ACLIGHT_API Color8 terrain_albedo(int terrain_type);

// What is drawn behind the terrain (docs/gpu.md "Sky"). Retail clears the frame to black and
// draws the sky objects of the day group over it (the sky pass, from portal assets).
enum class SkyMode : std::uint8_t {
  kNone,      // retail's clear colour, black, and no sky objects
  kGradient,  // NON-RETAIL: a decorative gradient from the fog colour with a sun glow
  kRetail,    // the sky pass: TerrainRenderSettings::scene's sky objects (GameSky::Draw)
};

// What the frame draws besides the terrain, in retail's order (LScape::draw, docs/gpu.md "Draw
// order"): clear to black → sky_before (SkyMode::kRetail) → terrain → objects (opaque, then the
// alpha list) → sky_after (the weather pass, when after_drawn). Every draw is lit by
// outdoor_object_lighting of the frame's snapshot.
struct SceneDrawList {
  ObjectRenderer* renderer = nullptr;  // every gfx id below loaded
  std::vector<ObjectDraw> sky_before, objects, sky_after;
  SkyPassState before_state, after_state;
  bool after_drawn = false;
  bool red_only_ambient = true;  // SetWorldAmbientLight's red-only reading (the default)
};

struct TerrainRenderSettings {
  int width = 512;
  int height = 512;
  Camera camera;
  LightingModel model;
  AlbedoMode albedo = AlbedoMode::kPalette;
  UboLayout layout = UboLayout::kB;
  SkyMode sky = SkyMode::kNone;
  // The player's "Disable distance fog" option, inverted (LScape m_fFogEnabled). The device fogs
  // when this is on, the snapshot's fog_on (FOGENABLE) is on and the camera is a perspective one
  // (the orthographic top view is a map view, where SmartBox::DisableFogging turns fog off).
  bool fog = true;
  // Sky objects (with SkyMode::kRetail) and static objects; nullptr: terrain only.
  const SceneDrawList* scene = nullptr;
};

// What TerrainRenderer::upload_textures put on the GPU.
struct TerrainTextureUpload {
  std::size_t cells = 0;     // cells textured
  std::size_t surfaces = 0;  // distinct palette codes (one array layer each)
  std::size_t arrays = 0;    // array textures (one per edge N and address mode, split at the
                             // driver's layer limit)
  std::size_t bytes = 0;     // of every mip level uploaded
};

// Uploads a scene once and renders frames of it into an offscreen framebuffer.
class ACLIGHT_API TerrainRenderer {
 public:
  static Result<std::unique_ptr<TerrainRenderer>> create(GlContext& context,
                                                         const TerrainScene& scene, int width,
                                                         int height);
  ~TerrainRenderer();
  // The retail terrain textures of the scene's cells (LandSurf::SelectTerrain per cell): each
  // distinct palette code's mip chain from `cache` becomes one layer of a 2D array texture; cells
  // whose code is single-texture sample with WRAP, the others with CLAMP (D3DPolyRender::
  // SetSurface), trilinear, the cache's mip levels. The cells' counts are released again once
  // uploaded (the GPU holds the copies; a cache with retain_released keeps them for the next
  // upload). A surface whose build failed is an Error naming the cell, the pcode and the missing
  // id (retail would draw it white). Needed once before drawing with AlbedoMode::kRetail; a
  // second call replaces the textures.
  Result<TerrainTextureUpload> upload_textures(LandSurfCache& cache);
  // Draws one frame (the UBO is built from the snapshot for this frame) and waits for it.
  Status draw(const AtmosphereSnapshot& snapshot, const TerrainRenderSettings& settings);
  // The last frame, rows top to bottom.
  RgbaImage read_image() const;

  struct Impl;  // private to src/gpu

 private:
  TerrainRenderer();
  std::unique_ptr<Impl> impl_;
};

// One frame to an image: create + draw + read_image.
ACLIGHT_API Result<RgbaImage> render_terrain(GlContext& context, const TerrainScene& scene,
                                             const AtmosphereSnapshot& snapshot,
                                             const TerrainRenderSettings& settings);

}  // namespace aclight
