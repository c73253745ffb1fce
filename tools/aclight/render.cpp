// aclight render: lit terrain to PNG (issue 5). --compare renders a second model beside the
// first, with labels.
#ifdef ACLIGHT_HAVE_GL

#include <cstdio>
#include <memory>

#include "aclight/load_region.hpp"
#include "command.hpp"
#include "moment.hpp"
#include "render_cell.hpp"
#include "render_common.hpp"

namespace aclight::cli {
inline namespace ACLIGHT_FILE_LOCAL {

struct RenderArgs {
  std::string region;
  TerrainArgs terrain;
  std::string view = "top";
  std::string size;
  MomentArgs moment;
  std::string model = "retail-terrain";
  std::string compare;
  AlbedoArgs albedo;
  CameraArgs camera;
  std::string fog = "on";
  SceneArgs scene;
  std::string output;
  CellRenderArgs cell;
};

int run(const RenderArgs& a) {
  if (!a.cell.cell.empty()) {
    CellRenderArgs cell = a.cell;
    cell.portal = a.scene.portal;  // one --portal for the sky, the objects and the cells
    return run_render_cell(cell, a.camera, a.size, a.output);
  }
  if (a.region.empty() || (a.moment.time.empty() && a.moment.t.empty())) {
    (void)fail("render needs REGION and one of --time, --t (or --cell with --portal, --cell-dat)");
    return 2;
  }
  auto region = load_region(a.region);
  if (!region) return fail(region.error());
  auto moment = to_moment(a.moment);
  if (!moment) return fail(moment.error());
  auto snapshot = snapshot_at(*region, *moment);
  if (!snapshot) return fail(snapshot.error());
  auto model = model_by_name(a.model);
  if (!model) return fail(model.error());
  std::optional<LightingModel> second;
  if (!a.compare.empty()) {
    auto m = model_by_name(a.compare);
    if (!m) return fail(m.error());
    second = *m;
  }
  if (a.view != "top" && a.view != "perspective")
    return fail("--view: top or perspective, got \"" + a.view + "\"");
  if (a.fog != "on" && a.fog != "off") return fail("--fog: on or off, got \"" + a.fog + "\"");
  auto sky = sky_mode(a.scene);
  if (!sky) return fail(sky.error());
  auto albedo = albedo_mode(a.albedo, a.scene.portal, a.region);
  if (!albedo) return fail(albedo.error());
  const bool top = a.view == "top" && a.camera.eye.empty();
  std::pair<int, int> size = top ? std::make_pair(768, 768) : std::make_pair(1280, 720);
  if (!a.size.empty()) {
    auto s = parse_size(a.size);
    if (!s) return fail(s.error());
    size = *s;
  }
  std::optional<std::pair<int, int>> viewer;
  if (auto eye = eye_point(a.camera)) {
    viewer = block_of(eye->x, eye->y);
    if (!viewer && a.terrain.lod == "retail")
      return fail("--lod retail: the --eye point lies outside the 255 x 255 landblock grid");
  }
  if (!viewer && a.view == "perspective" && a.terrain.lod == "retail") {
    // The rings centre on the viewer: the block under perspective_view's eye, found from the
    // full-resolution scene (the camera depends only on its extent).
    TerrainArgs full = a.terrain;
    full.lod = "full";
    auto probe = load_terrain_scene(*region, full);
    if (!probe) return fail(probe.error());
    const Camera c = Camera::perspective_view(*probe, float(size.first) / float(size.second));
    viewer = block_of(probe->origin_x + c.eye.x, probe->origin_y + c.eye.y);
  }
  auto scene = load_terrain_scene(*region, a.terrain, viewer);
  if (!scene) return fail(scene.error());
  auto ctx = GlContext::create();
  if (!ctx) return fail(ctx.error());

  TerrainRenderSettings settings;
  settings.width = size.first;
  settings.height = size.second;
  const float aspect = float(size.first) / float(size.second);
  auto camera = make_camera(a.camera, *scene, aspect);
  if (!camera) return fail(camera.error());
  if (*camera) {
    settings.camera = **camera;
  } else {
    settings.camera =
        a.view == "top" ? Camera::top(*scene) : Camera::perspective_view(*scene, aspect);
  }
  settings.fog = a.fog == "on";
  settings.albedo = *albedo;
  settings.model = *model;
  auto retail = make_retail_scene(**ctx, a.scene, *sky, a.terrain, *scene);
  if (!retail) return fail(retail.error());
  if (Status st =
          prepare_scene_frame(retail->get(), *sky, *snapshot, *scene, settings, snapshot->time);
      !st) {
    return fail(st.error());
  }
  auto renderer = TerrainRenderer::create(**ctx, *scene, size.first, size.second);
  if (!renderer) return fail(renderer.error());
  if (*albedo == AlbedoMode::kRetail) {
    auto up = upload_retail_textures(**renderer, *region, texture_portal(a.scene.portal, a.region),
                                     !a.albedo.resampled_lod);
    if (!up) return fail(up.error());
  }
  if (Status st = (*renderer)->draw(*snapshot, settings); !st) return fail(st.error());
  RgbaImage image = (*renderer)->read_image();
  if (second) {
    settings.model = *second;
    if (Status st = (*renderer)->draw(*snapshot, settings); !st) return fail(st.error());
    char title[160];
    std::snprintf(title, sizeof title, "%s  t = %.4f  day group %d (%s)", region->name.c_str(),
                  static_cast<double>(snapshot->t), snapshot->day_group,
                  snapshot->day_group_name.c_str());
    image = compose_sheet({{image, (*renderer)->read_image()}}, {}, {a.model, a.compare}, title);
  }
  if (Status st = write_png_rgba(a.output, image); !st) return fail(st.error());
  std::printf("wrote %s (%dx%d)\n", a.output.c_str(), image.width, image.height);
  return 0;
}

CommandRegistrar reg{
    "render", "lit terrain to PNG; --compare puts two models side by side",
    [](CLI::App& app) -> Runner {
      auto a = std::make_shared<RenderArgs>();
      app.add_option("REGION", a->region, "client_portal.dat, region JSON, or builtin");
      add_terrain_options(app, a->terrain);
      app.add_option("--view", a->view, "top or perspective")->capture_default_str();
      app.add_option("--size", a->size, "WxH (default 768x768 top, 1280x720 perspective)");
      add_moment_options(app, a->moment);
      app.get_option_group("moment")->require_option(0, 1);  // none with --cell
      app.add_option("--model", a->model, "lighting model")->capture_default_str();
      app.add_option("--compare", a->compare, "a second model, rendered beside the first");
      add_albedo_options(app, a->albedo);
      add_camera_options(app, a->camera);
      app.add_option("--fog", a->fog, "on, or off (the player's \"Disable distance fog\" option)")
          ->capture_default_str();
      add_scene_options(app, a->scene);
      app.add_option("-o,--output", a->output, "output PNG")->required();
      add_cell_render_options(app, a->cell);
      return [a] { return run(*a); };
    }};

}  // namespace ACLIGHT_FILE_LOCAL
}  // namespace aclight::cli

#endif  // ACLIGHT_HAVE_GL
