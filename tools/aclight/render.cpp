// aclight render: lit terrain to PNG (issue 5). --compare renders a second model beside the
// first, with labels.
#ifdef ACLIGHT_HAVE_GL

#include <cstdio>
#include <memory>

#include "aclight/json.hpp"
#include "aclight/load_region.hpp"
#include "command.hpp"
#include "moment.hpp"
#include "render_cell.hpp"
#include "render_common.hpp"
#include "render_frame.hpp"

namespace aclight::cli {
inline namespace ACLIGHT_FILE_LOCAL {

// FrameParams (render_frame.hpp) holds the options; the image comes from render_frame, which
// `view` serves too.
struct RenderArgs : FrameParams {
  std::string region;
  std::string output;
  CellRenderArgs cell;
  bool lenient = false;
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
  FrameParams params = a;
  params.region_arg = a.region;
  if (Status st = check_frame_args(params); !st) return fail_usage(st.error());
  auto region = load_region(a.region, RegionJsonOptions{a.lenient});
  if (!region) return fail(region.error());
  FrameSession session;
  AtmosphereSnapshot used;
  auto image = render_frame(*region, params, session, &used);
  if (!image) return fail(image.error());
  if (Status st = write_png_rgba(a.output, *image); !st) return fail(st.error());
  // Notes, on stderr: the result is the file (docs/cli.md "stdout and stderr").
  std::fprintf(stderr, "wrote %s (%dx%d)\n", a.output.c_str(), image->width, image->height);
  std::fprintf(stderr, "lit at t %s, day group %d \"%s\"\n", format_float_shortest(used.t).c_str(),
               used.day_group, used.day_group_name.c_str());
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
      add_settings_options(app, a->settings);
      add_model_param_options(app, a->params);
      app.add_option("-o,--output", a->output, "output PNG")->required();
      add_cell_render_options(app, a->cell);
      add_lenient_flag(app, a->lenient);
      return [a] { return run(*a); };
    }};

}  // namespace ACLIGHT_FILE_LOCAL
}  // namespace aclight::cli

#endif  // ACLIGHT_HAVE_GL
