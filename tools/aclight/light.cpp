// `aclight light REGION (--time S | --t F) [--group N] --normal X,Y,Z --model M [settings]
// [model parameters] [--json]`: one vertex's colour under the snapshot at that moment, with a
// LightingModel preset (lighting.hpp) and its parameters (docs/sky.md "Command line").
#include <cstdlib>
#include <iostream>
#include <memory>

#include "aclight/lighting.hpp"
#include "aclight/load_region.hpp"
#include "aclight/sky.hpp"
#include "command.hpp"
#include "moment.hpp"
#include "sky_json.hpp"
#include "sky_settings.hpp"

namespace aclight::cli {
inline namespace ACLIGHT_FILE_LOCAL {

struct LightArgs {
  std::string region;
  MomentArgs moment;
  std::string normal;
  std::string model;
  SettingsArgs settings;
  ModelParamArgs params;
  bool json = false;
  bool lenient = false;
};

std::optional<Vec3> parse_vec3(const std::string& text) {
  float v[3];
  std::size_t pos = 0;
  for (int i = 0; i < 3; ++i) {
    const std::size_t end = text.find(',', pos);
    if ((i < 2) == (end == std::string::npos)) return std::nullopt;
    const std::optional<float> x =
        parse_float(text.substr(pos, end == std::string::npos ? std::string::npos : end - pos));
    if (!x) return std::nullopt;
    v[i] = *x;
    pos = end + 1;
  }
  return Vec3{v[0], v[1], v[2]};
}

int run_light(const LightArgs& args) {
  Result<Moment> moment = to_moment(args.moment);
  if (!moment) return fail_usage(moment.error());
  const std::optional<Vec3> normal = parse_vec3(args.normal);
  if (!normal)
    return fail_usage("--normal: '" + args.normal + "' is not X,Y,Z (three finite numbers)");
  const std::optional<LightingModel> preset = LightingModel::from_name(args.model);
  if (!preset) {
    std::string names;
    for (std::string_view n : lighting_model_names())
      names += (names.empty() ? "" : ", ") + std::string(n);
    return fail_usage("--model: unknown model '" + args.model + "' (one of: " + names + ")");
  }
  Result<SnapshotSettings> settings = to_settings(args.settings);
  if (!settings) return fail_usage(settings.error());
  Result<std::vector<LightingModel>> models = apply_model_params({*preset}, args.params, *settings);
  if (!models) return fail_usage(models.error());
  const LightingModel* model = &models->front();
  Result<Region> region = load_region_arg(args.region, args.lenient);
  if (!region) return fail(region.error());
  Result<AtmosphereSnapshot> snap = snapshot_at(*region, *moment, *settings);
  if (!snap) return fail(snap.error());
  const FrameLighting frame = make_frame_lighting(snap->lighting(), *model);
  const Rgb rgb = light_vertex(frame, *normal);
  const Rgba8 rgb8 = to_rgba8(rgb);
  if (args.json) {
    nlohmann::ordered_json j;
    j["model"] = std::string(model->name());
    j["normal"] = json_vec3(*normal);
    j["t"] = json_float(snap->t);
    j["day_group"] = snap->day_group;
    j["day_group_name"] = snap->day_group_name;
    j["settings"] = settings_json(*settings);
    j["ndotl_floor"] = json_float(model->ndotl_floor);
    j["sun_ambient_scale"] = json_float(model->sun_ambient_scale);
    j["red_only_ambient"] = model->red_only_ambient;
    j["baked_ambient"] =
        model->baked_cell_ambient
            ? nlohmann::ordered_json::array({json_float(model->baked_cell_ambient->r),
                                             json_float(model->baked_cell_ambient->g),
                                             json_float(model->baked_cell_ambient->b)})
            : nlohmann::ordered_json(nullptr);
    j["rgb"] = {json_float(rgb.r), json_float(rgb.g), json_float(rgb.b)};
    j["rgb8"] = {rgb8.r, rgb8.g, rgb8.b};
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << model->name() << " at t " << json_float(snap->t).dump() << " (day group "
            << snap->day_group << " \"" << snap->day_group_name << "\"): rgb ("
            << json_float(rgb.r).dump() << ", " << json_float(rgb.g).dump() << ", "
            << json_float(rgb.b).dump() << "), rgb8 (" << int{rgb8.r} << ", " << int{rgb8.g} << ", "
            << int{rgb8.b} << ")\n";
  return 0;
}

CommandRegistrar reg{
    "light", "one vertex's colour at a moment under a lighting model", [](CLI::App& app) -> Runner {
      auto args = std::make_shared<LightArgs>();
      app.add_option("REGION", args->region, "client_portal.dat, region JSON, or 'builtin'")
          ->required();
      add_moment_options(app, args->moment);
      app.add_option("--normal", args->normal, "vertex normal X,Y,Z (AC space, z up)")->required();
      app.add_option("--model", args->model,
                     "lighting model: retail-terrain, retail-object, seed, "
                     "legacy-terrain, legacy-mesh, legacy-sky")
          ->required();
      add_settings_options(app, args->settings);
      add_model_param_options(app, args->params);
      app.add_flag("--json", args->json, "print one JSON object");
      add_lenient_flag(app, args->lenient);
      return [args] { return run_light(*args); };
    }};

}  // namespace ACLIGHT_FILE_LOCAL
}  // namespace aclight::cli
