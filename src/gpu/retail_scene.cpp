// RetailScene: LandBlockInfo objects through landblock_parts, GameSky through GameSkyObjects and
// sky_draws, into one SceneDrawList (docs/gpu.md "Draw order").
#include <algorithm>
#include <cmath>

#include "aclight/asset_cache.hpp"
#include "aclight/gl_scene.hpp"
#include "aclight/landblock.hpp"

namespace aclight {

RetailScene::~RetailScene() = default;

Result<std::unique_ptr<RetailScene>> RetailScene::create(GlContext& context,
                                                         std::shared_ptr<const AssetCache> assets) {
  if (!assets) return Error{ErrorCode::kBadValue, "a retail scene needs an asset cache"};
  std::unique_ptr<RetailScene> s(new RetailScene());
  s->assets_ = std::move(assets);
  ACLIGHT_TRY_ASSIGN(s->renderer_, ObjectRenderer::create(context));
  s->list_.renderer = s->renderer_.get();
  return s;
}

Status RetailScene::load_all(const std::vector<ObjectDraw>& draws) {
  for (const ObjectDraw& d : draws) ACLIGHT_TRY(renderer_->load(*assets_, d.gfx_id));
  return {};
}

Status RetailScene::add_landblock_objects(const TerrainScene& scene) {
  std::vector<ObjectDraw> added;
  for (const TerrainBlock& b : scene.blocks) {
    const std::uint32_t id = (b.block_id & 0xFFFF0000u) | 0xFFFEu;
    auto info = assets_->landblock_info(id);
    if (!info) {
      if (info.error().code == ErrorCode::kNotFound &&
          info.error().message.find("no cell dat") == std::string::npos) {
        continue;  // no LandBlockInfo: a block without objects
      }
      return info.error();
    }
    ACLIGHT_TRY_ASSIGN(const std::vector<ScenePart> parts, landblock_parts(*assets_, **info));
    for (const ScenePart& p : parts)
      added.push_back(object_draw(p, scene.origin_x, scene.origin_y));
  }
  ACLIGHT_TRY(load_all(added));
  list_.objects.insert(list_.objects.end(), added.begin(), added.end());
  return {};
}

Status RetailScene::update_sky(const AtmosphereSnapshot& snapshot, const TerrainScene& scene,
                               Vec3 eye, const SkyPassContext& context, double now) {
  sky_.use_time(snapshot.sky_objects, context.weather_enabled, now);
  // The viewer's landblock and outdoor cell (8 × 8 cells of 24 units, numbered 1..64 column by
  // column) from its world position, clamped onto the grid.
  const double wx = static_cast<double>(eye.x) + scene.origin_x;
  const double wy = static_cast<double>(eye.y) + scene.origin_y;
  const int bx = std::clamp(static_cast<int>(std::floor(wx / 192.0)), 0, 254);
  const int by = std::clamp(static_cast<int>(std::floor(wy / 192.0)), 0, 254);
  const Vec3 local{static_cast<float>(wx - bx * 192.0), static_cast<float>(wy - by * 192.0), eye.z};
  const int cx = std::clamp(static_cast<int>(std::floor(local.x / 24.0f)), 0, 7);
  const int cy = std::clamp(static_cast<int>(std::floor(local.y / 24.0f)), 0, 7);
  const std::uint32_t cell =
      landblock_id(bx, by) - 0xFFFFu + static_cast<std::uint32_t>(cx * 8 + cy + 1);
  sky_.update_position(local, cell);
  ACLIGHT_TRY_ASSIGN(
      SkyDraws d, sky_draws(sky_, *assets_, context, bx, by, scene.origin_x, scene.origin_y, now));
  ACLIGHT_TRY(load_all(d.before_draws));
  ACLIGHT_TRY(load_all(d.after_draws));
  list_.sky_before = std::move(d.before_draws);
  list_.sky_after = std::move(d.after_draws);
  list_.before_state = d.before.state;
  list_.after_state = d.after.state;
  list_.after_drawn = d.after.drawn;
  return {};
}

void RetailScene::clear_sky() {
  list_.sky_before.clear();
  list_.sky_after.clear();
  list_.after_drawn = false;
}

}  // namespace aclight
