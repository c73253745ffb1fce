// render_frame: `render`'s parameters to its image (see render_frame.hpp).
#ifdef ACLIGHT_HAVE_GL

#include "render_frame.hpp"

#include <cstdio>
#include <optional>

#include "aclight/sky.hpp"

namespace aclight::cli {

struct FrameSession::Cache {
  std::string key;  // terrain options, viewer block and size the scene and renderer were made for
  TerrainScene scene;
  std::unique_ptr<TerrainRenderer> renderer;
};

// The perspective view's viewer block, found from the full-resolution scene, for the terrain
// options and size it was found for.
struct FrameSession::Probe {
  std::string key;
  std::optional<std::pair<int, int>> viewer;
};

FrameSession::FrameSession() = default;
FrameSession::~FrameSession() {
  cache_.reset();  // the renderer's GL objects go before the context
  context_.reset();
}

inline namespace ACLIGHT_FILE_LOCAL {

Error bad(const std::string& message) {
  return Error{ErrorCode::kBadValue, message};
}

std::string cache_key(const TerrainArgs& t, std::optional<std::pair<int, int>> viewer,
                      std::pair<int, int> size) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "|%d|%d,%d|%dx%d", t.blocks, viewer ? viewer->first : -1,
                viewer ? viewer->second : -1, size.first, size.second);
  return t.terrain + "|" + t.block + "|" + t.lod + buf;
}

}  // namespace ACLIGHT_FILE_LOCAL

Status check_frame_args(const FrameParams& a) {
  ACLIGHT_TRY(to_moment(a.moment));
  ACLIGHT_TRY_ASSIGN(SnapshotSettings settings, to_settings(a.settings));
  ACLIGHT_TRY_ASSIGN(LightingModel model, model_by_name(a.model));
  std::vector<LightingModel> models{model};
  if (!a.compare.empty()) {
    ACLIGHT_TRY_ASSIGN(LightingModel m, model_by_name(a.compare));
    models.push_back(m);
  }
  if (a.view != "top" && a.view != "perspective")
    return bad("--view: top or perspective, got \"" + a.view + "\"");
  if (a.fog != "on" && a.fog != "off") return bad("--fog: on or off, got \"" + a.fog + "\"");
  ACLIGHT_TRY_ASSIGN(SkyMode sky, sky_mode(a.scene));
  ACLIGHT_TRY(apply_model_params(std::move(models), a.params, settings,
                                 a.scene.objects || sky == SkyMode::kRetail));
  ACLIGHT_TRY(albedo_mode(a.albedo, a.scene.portal, a.region_arg));
  if (!a.size.empty()) ACLIGHT_TRY(parse_size(a.size));
  ACLIGHT_TRY(check_terrain_args(a.terrain));
  // make_camera's own checks, against an empty scene (only the origin is read).
  ACLIGHT_TRY(make_camera(a.camera, TerrainScene{}, 1.0f));
  return {};
}

Result<RgbaImage> render_frame(const Region& region, const FrameParams& a, FrameSession& session,
                               AtmosphereSnapshot* used) {
  ACLIGHT_TRY_ASSIGN(Moment moment, to_moment(a.moment));
  ACLIGHT_TRY_ASSIGN(SnapshotSettings snapshot_settings, to_settings(a.settings));
  ACLIGHT_TRY_ASSIGN(LightingModel model, model_by_name(a.model));
  std::optional<LightingModel> second;
  if (!a.compare.empty()) {
    ACLIGHT_TRY_ASSIGN(LightingModel m, model_by_name(a.compare));
    second = m;
  }
  // The model parameters and the enclosed cell (sky_settings.hpp); objects and the sky pass read
  // the red-only switch and the cell's ambient too.
  {
    ACLIGHT_TRY_ASSIGN(SkyMode sky_for_objects, sky_mode(a.scene));
    std::vector<LightingModel> models{model};
    if (second) models.push_back(*second);
    ACLIGHT_TRY_ASSIGN(models,
                       apply_model_params(std::move(models), a.params, snapshot_settings,
                                          a.scene.objects || sky_for_objects == SkyMode::kRetail));
    model = models[0];
    if (second) second = models[1];
  }
  ACLIGHT_TRY_ASSIGN(AtmosphereSnapshot snapshot, snapshot_at(region, moment, snapshot_settings));
  if (used != nullptr) *used = snapshot;
  if (a.view != "top" && a.view != "perspective")
    return bad("--view: top or perspective, got \"" + a.view + "\"");
  if (a.fog != "on" && a.fog != "off") return bad("--fog: on or off, got \"" + a.fog + "\"");
  ACLIGHT_TRY_ASSIGN(SkyMode sky, sky_mode(a.scene));
  ACLIGHT_TRY_ASSIGN(AlbedoMode albedo, albedo_mode(a.albedo, a.scene.portal, a.region_arg));
  const bool top = a.view == "top" && a.camera.eye.empty();
  std::pair<int, int> size = top ? std::make_pair(768, 768) : std::make_pair(1280, 720);
  if (!a.size.empty()) {
    ACLIGHT_TRY_ASSIGN(size, parse_size(a.size));
  }
  std::optional<std::pair<int, int>> viewer;
  if (auto eye = eye_point(a.camera)) {
    viewer = block_of(eye->x, eye->y);
    if (!viewer && a.terrain.lod == "retail")
      return bad("--lod retail: the --eye point lies outside the 255 x 255 landblock grid");
  }
  if (!viewer && a.view == "perspective" && a.terrain.lod == "retail") {
    // The rings centre on the viewer: the block under perspective_view's eye, found from the
    // full-resolution scene (the camera depends only on its extent).
    TerrainArgs full = a.terrain;
    full.lod = "full";
    const std::string probe_key = cache_key(full, std::nullopt, size);
    if (!session.probe_ || session.probe_->key != probe_key) {
      session.probe_.reset();
      ACLIGHT_TRY_ASSIGN(TerrainScene probe, load_terrain_scene(region, full));
      const Camera c = Camera::perspective_view(probe, float(size.first) / float(size.second));
      session.probe_ = std::make_unique<FrameSession::Probe>(FrameSession::Probe{
          probe_key, block_of(probe.origin_x + c.eye.x, probe.origin_y + c.eye.y)});
    }
    viewer = session.probe_->viewer;
  }
  // The renderer holds the terrain textures too: a change of albedo or texture source rebuilds it.
  const std::string key = cache_key(a.terrain, viewer, size) + "|" + a.albedo.albedo + "|" +
                          (a.albedo.resampled_lod ? "r" : "l") + "|" + a.scene.portal + "|" +
                          a.region_arg;
  if (!session.cache_ || session.cache_->key != key) {
    session.cache_.reset();
    ACLIGHT_TRY_ASSIGN(TerrainScene scene, load_terrain_scene(region, a.terrain, viewer));
    if (!session.context_) {
      ACLIGHT_TRY_ASSIGN(session.context_, GlContext::create());
    }
    auto cache = std::make_unique<FrameSession::Cache>();
    cache->key = key;
    cache->scene = std::move(scene);
    ACLIGHT_TRY_ASSIGN(cache->renderer, TerrainRenderer::create(*session.context_, cache->scene,
                                                                size.first, size.second));
    if (albedo == AlbedoMode::kRetail) {
      ACLIGHT_TRY(upload_retail_textures(*cache->renderer, region,
                                         texture_portal(a.scene.portal, a.region_arg),
                                         !a.albedo.resampled_lod));
    }
    session.cache_ = std::move(cache);
  }
  const TerrainScene& scene = session.cache_->scene;
  TerrainRenderer& renderer = *session.cache_->renderer;

  TerrainRenderSettings settings;
  settings.width = size.first;
  settings.height = size.second;
  const float aspect = float(size.first) / float(size.second);
  ACLIGHT_TRY_ASSIGN(std::optional<Camera> camera, make_camera(a.camera, scene, aspect));
  if (camera) {
    settings.camera = *camera;
  } else {
    settings.camera =
        a.view == "top" ? Camera::top(scene) : Camera::perspective_view(scene, aspect);
  }
  settings.fog = a.fog == "on";
  settings.albedo = albedo;
  settings.model = model;
  // The sky pass and static objects (render_common.hpp), loaded for each frame.
  ACLIGHT_TRY_ASSIGN(std::unique_ptr<RetailScene> retail,
                     make_retail_scene(*session.context_, a.scene, sky, a.terrain, scene));
  if (retail) retail->draw_list().red_only_ambient = model.red_only_ambient;
  ACLIGHT_TRY(prepare_scene_frame(retail.get(), sky, snapshot, scene, settings, snapshot.time,
                                  snapshot_settings.environs != 0));
  ACLIGHT_TRY(renderer.draw(snapshot, settings));
  RgbaImage image = renderer.read_image();
  if (second) {
    settings.model = *second;
    ACLIGHT_TRY(renderer.draw(snapshot, settings));
    char title[160];
    std::snprintf(title, sizeof title, "%s  t = %.4f  day group %d (%s)", region.name.c_str(),
                  static_cast<double>(snapshot.t), snapshot.day_group,
                  snapshot.day_group_name.c_str());
    image = compose_sheet({{image, renderer.read_image()}}, {}, {a.model, a.compare}, title);
  }
  return image;
}

}  // namespace aclight::cli

#endif  // ACLIGHT_HAVE_GL
