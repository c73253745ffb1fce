// Shared by `render` and `demo`: terrain selection (--terrain, --block, --blocks), image size
// parsing and the model-name lookup.
#pragma once

#ifdef ACLIGHT_HAVE_GL

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "aclight/builtin_terrain.hpp"
#include "aclight/gl.hpp"
#include "aclight/region.hpp"
#include "aclight/result.hpp"

namespace aclight::cli {

struct TerrainArgs {
  std::string terrain = "builtin";  // builtin | flat | CELL.dat
  std::string block;                // 0xXXYY, the south-west block
  int blocks = 0;                   // per side; 0 = the default
  std::string lod = "retail";       // retail | full
};

void add_terrain_options(CLI::App& app, TerrainArgs& args);
// The arguments alone: --block 0xXXYY, the area inside the grid, --lod retail|full.
Status check_terrain_args(const TerrainArgs& args);

// --eye X,Y,Z --target X,Y,Z --fov DEG (docs/gpu.md "Command line"): AC world units,
// z up, vertical field of view (retail 67.5°).
struct CameraArgs {
  std::string eye, target;
  double fov = 67.5;
};
void add_camera_options(CLI::App& app, CameraArgs& args);
// The perspective camera the arguments place, in the scene's coordinates (world minus the scene
// origin); nullopt when neither --eye nor --target is given. Errors: only one of them, a bad
// triple, equal points, a field of view outside (0, 180).
Result<std::optional<Camera>> make_camera(const CameraArgs& args, const TerrainScene& scene,
                                          float aspect);
// The --eye point in world units, when given and valid.
std::optional<Vec3> eye_point(const CameraArgs& args);
// The landblocks the arguments name and their scene (height table: terrain_height_table for
// builtin/flat, the region's own table for a cell dat, as retail uses it). With --lod retail the
// blocks are generated for a viewer in block `viewer` (default: the area's centre block), and
// blocks of the area outside its 11 × 11 window are left out.
Result<TerrainScene> load_terrain_scene(const Region& region, const TerrainArgs& args,
                                        std::optional<std::pair<int, int>> viewer = {});
// The landblock (x, y) holding world point (x, y): floor(x / 192), floor(y / 192); nullopt off
// the 255 × 255 grid.
std::optional<std::pair<int, int>> block_of(float x, float y);
// "WxH" → (W, H), each 16..8192.
Result<std::pair<int, int>> parse_size(const std::string& text);
Result<LightingModel> model_by_name(const std::string& name);

// --portal, --sky and --objects (docs/gpu.md "Command line"): the sky pass and the
// static objects from portal assets.
struct SceneArgs {
  std::string portal;  // client_portal.dat
  std::string sky;     // retail | none | gradient; empty: retail with --portal, else none
  bool objects = false;
};
void add_scene_options(CLI::App& app, SceneArgs& args);
// The --sky value after its default.
Result<SkyMode> sky_mode(const SceneArgs& args);
// The cell dat objects come from: --terrain when it is a dat, else client_cell_1.dat beside
// --portal (what `aclight synth assets` writes), else none.
std::string object_cell_dat(const SceneArgs& scene, const TerrainArgs& terrain);
// The RetailScene of the arguments (nullptr when neither the sky pass nor objects are asked
// for), with the scene's static objects added.
Result<std::unique_ptr<RetailScene>> make_retail_scene(GlContext& context, const SceneArgs& args,
                                                       SkyMode sky, const TerrainArgs& terrain,
                                                       const TerrainScene& scene);
// One frame of the scene: the sky lists for `snapshot` and the camera's eye (SkyMode::kRetail),
// and the settings' scene pointer. `override_enabled`: an environs override is active (the sky
// pass hides the objects flagged so, docs/gpu.md "Sky pass").
Status prepare_scene_frame(RetailScene* scene, SkyMode sky, const AtmosphereSnapshot& snapshot,
                           const TerrainScene& terrain, TerrainRenderSettings& settings, double now,
                           bool override_enabled = false);

// --albedo retail|palette|white and --resampled-lod (docs/terrain-texture.md "Drawing"); the
// terrain textures come from SceneArgs' --portal, and retail is the default when it is given.
struct AlbedoArgs {
  std::string albedo;          // "" = retail with --portal, else palette
  bool resampled_lod = false;  // MergeOptions::literal_reduced_detail off
};
void add_albedo_options(CLI::App& app, AlbedoArgs& args);
// The mode the arguments select, `portal` being --portal; `region_arg` stands in for it when it
// is a portal dat. Errors: an unknown name, retail with no portal dat.
Result<AlbedoMode> albedo_mode(const AlbedoArgs& args, const std::string& portal,
                               const std::string& region_arg);
// The retail terrain textures of the renderer's scene, merged from `portal_path` through the
// region's TexMerge (strict: a missing image is an error naming its id) into a LandSurfCache, and
// uploaded.
Result<TerrainTextureUpload> upload_retail_textures(TerrainRenderer& renderer, const Region& region,
                                                    const std::string& portal_path,
                                                    bool literal_reduced_detail = true);
// The dat the terrain textures come from: `portal` (--portal), else `region_arg` when it is a
// portal dat, else "".
std::string texture_portal(const std::string& portal, const std::string& region_arg);

}  // namespace aclight::cli

#endif  // ACLIGHT_HAVE_GL
