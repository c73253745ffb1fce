// The retail outdoor scene around a TerrainScene (library aclight_gl; docs/gpu.md "Draw order"):
// the static objects of its landblocks' LandBlockInfos and the sky objects of GameSky, kept
// across frames as retail keeps them, turned into the SceneDrawList the terrain renderer draws.
#pragma once

#include <cstdint>
#include <memory>

#include "aclight/export.hpp"
#include "aclight/gl_context.hpp"
#include "aclight/gl_objects.hpp"
#include "aclight/gl_renderer.hpp"
#include "aclight/result.hpp"
#include "aclight/scene_sky.hpp"
#include "aclight/sky.hpp"

namespace aclight {

class ACLIGHT_API RetailScene {
 public:
  static Result<std::unique_ptr<RetailScene>> create(GlContext& context,
                                                     std::shared_ptr<const AssetCache> assets);
  ~RetailScene();

  // The objects and buildings of every LandBlockInfo (0xXXYYFFFE) the cell dat holds for the
  // scene's blocks (blocks without one have no objects), placed in scene coordinates, their
  // meshes loaded. Errors: no cell dat, a bad record, a missing mesh (naming the id).
  Status add_landblock_objects(const TerrainScene& scene);

  // One frame of GameSky: use_time(snapshot.sky_objects, weather, now), update_position for a
  // viewer at `eye` (scene coordinates; its landblock and outdoor cell from the world position),
  // then the pass lists, their meshes loaded. `now` is seconds (the UV scroll's clock).
  Status update_sky(const AtmosphereSnapshot& snapshot, const TerrainScene& scene, Vec3 eye,
                    const SkyPassContext& context, double now);
  // Drops the sky lists (a frame with SkyMode::kNone).
  void clear_sky();

  const SceneDrawList& draw_list() const { return list_; }
  SceneDrawList& draw_list() { return list_; }
  const GameSkyObjects& sky() const { return sky_; }

 private:
  RetailScene() = default;
  Status load_all(const std::vector<ObjectDraw>& draws);

  std::shared_ptr<const AssetCache> assets_;
  std::unique_ptr<ObjectRenderer> renderer_;
  GameSkyObjects sky_;
  SceneDrawList list_;
};

}  // namespace aclight
