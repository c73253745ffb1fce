// --environs, --always-daylight, --enclosed-cell and the model parameters (see sky_settings.hpp).
#include "sky_settings.hpp"

#include <cerrno>
#include <cstdlib>

#include "command.hpp"
#include "moment.hpp"

namespace aclight::cli {

void add_settings_options(CLI::App& app, SettingsArgs& args) {
  app.add_option("--environs", args.environs,
                 "the server's environs option N, settled (1-6, 9999; 0: none)");
  app.add_flag("--always-daylight", args.always_daylight,
               "the player's always-daylight option: lighting from noon (t 0.5) of the day group; "
               "fog and sky objects at the real time");
  app.add_flag("--enclosed-cell", args.enclosed_cell,
               "the viewer in an enclosed cell: object ambient 0.2 white");
}

Result<SnapshotSettings> to_settings(const SettingsArgs& args) {
  SnapshotSettings s;
  s.always_daylight = args.always_daylight;
  s.enclosed_cell = args.enclosed_cell;
  if (!args.environs.empty()) {
    char* end = nullptr;
    errno = 0;
    const long v = std::strtol(args.environs.c_str(), &end, 10);
    if (end != args.environs.c_str() + args.environs.size() || errno != 0 || v < -0x7FFFFFFF ||
        v > 0x7FFFFFFF) {
      return Error{ErrorCode::kParse, "--environs: '" + args.environs + "' is not an integer"};
    }
    const int option = static_cast<int>(v);
    if (option != 0 && !environs_option(option)) {
      const bool sounds = option >= 101 && option <= 124;
      return Error{ErrorCode::kParse,
                   "--environs: " + args.environs +
                       (sounds ? " changes sounds only, not the lighting" : " is not an option") +
                       " (lighting options: 1-6, 9999; 0: none)"};
    }
    s.environs = option;
  }
  return s;
}

nlohmann::ordered_json settings_json(const SnapshotSettings& settings) {
  nlohmann::ordered_json j;
  j["environs"] = settings.environs;
  j["always_daylight"] = settings.always_daylight;
  j["enclosed_cell"] = settings.enclosed_cell;
  return j;
}

void add_model_param_options(CLI::App& app, ModelParamArgs& args) {
  app.add_option("--ndotl-floor", args.ndotl_floor,
                 "the floor F of max(N.S, F) (seed, legacy-terrain; their preset: 0.08)");
  app.add_option("--sun-ambient-scale", args.sun_ambient_scale,
                 "the |S| factor of the seed model's ambient (preset 0.2)");
  app.add_option("--red-only-ambient", args.red_only_ambient,
                 "on (the preset) or off: SetWorldAmbientLight scales only red "
                 "(retail-object, and the objects of render)");
  app.add_option("--baked-ambient", args.baked_ambient,
                 "R,G,B: the cell ambient the legacy models baked once at load (floats), "
                 "instead of the moment's");
}

inline namespace ACLIGHT_FILE_LOCAL {

bool any_kind(const std::vector<LightingModel>& models,
              std::initializer_list<LightingModelKind> kinds) {
  for (const LightingModel& m : models) {
    for (LightingModelKind k : kinds) {
      if (m.kind == k) return true;
    }
  }
  return false;
}

Error unread(const std::string& option, const std::vector<LightingModel>& models,
             const std::string& readers) {
  std::string names;
  for (const LightingModel& m : models)
    names += (names.empty() ? "" : ", ") + std::string(m.name());
  return Error{ErrorCode::kParse, option + ": " + names + " does not read it (" + readers + ")"};
}

Result<float> float_option(const std::string& option, const std::string& text) {
  const std::optional<float> v = parse_float(text);
  if (!v) return Error{ErrorCode::kParse, option + ": '" + text + "' is not a finite number"};
  return *v;
}

}  // namespace ACLIGHT_FILE_LOCAL

Result<std::vector<LightingModel>> apply_model_params(std::vector<LightingModel> models,
                                                      const ModelParamArgs& args,
                                                      const SnapshotSettings& settings,
                                                      bool objects_drawn) {
  using K = LightingModelKind;
  if (!args.ndotl_floor.empty()) {
    if (!any_kind(models, {K::kSeed, K::kLegacyTerrain}))
      return unread("--ndotl-floor", models, "seed and legacy-terrain do");
    ACLIGHT_TRY_ASSIGN(float v, float_option("--ndotl-floor", args.ndotl_floor));
    for (LightingModel& m : models) m.ndotl_floor = v;
  }
  if (!args.sun_ambient_scale.empty()) {
    if (!any_kind(models, {K::kSeed})) return unread("--sun-ambient-scale", models, "seed does");
    ACLIGHT_TRY_ASSIGN(float v, float_option("--sun-ambient-scale", args.sun_ambient_scale));
    for (LightingModel& m : models) m.sun_ambient_scale = v;
  }
  if (!args.red_only_ambient.empty()) {
    if (args.red_only_ambient != "on" && args.red_only_ambient != "off") {
      return Error{ErrorCode::kParse,
                   "--red-only-ambient: on or off, got '" + args.red_only_ambient + "'"};
    }
    if (!objects_drawn && !any_kind(models, {K::kRetailObject})) {
      return unread("--red-only-ambient", models, "retail-object and render's --objects do");
    }
    for (LightingModel& m : models) m.red_only_ambient = args.red_only_ambient == "on";
  }
  if (!args.baked_ambient.empty()) {
    if (!any_kind(models, {K::kLegacyTerrain, K::kLegacyMesh, K::kLegacySky}))
      return unread("--baked-ambient", models, "the legacy models do");
    float v[3];
    std::size_t pos = 0;
    for (int i = 0; i < 3; ++i) {
      const std::size_t comma = args.baked_ambient.find(',', pos);
      const std::optional<float> x =
          (i < 2) == (comma != std::string::npos)
              ? parse_float(args.baked_ambient.substr(
                    pos, comma == std::string::npos ? std::string::npos : comma - pos))
              : std::nullopt;
      if (!x) {
        return Error{ErrorCode::kParse, "--baked-ambient: '" + args.baked_ambient +
                                            "' is not R,G,B (three finite numbers)"};
      }
      v[i] = *x;
      pos = comma + 1;
    }
    for (LightingModel& m : models) m.baked_cell_ambient = Rgb{v[0], v[1], v[2]};
  }
  if (settings.enclosed_cell) {
    if (!objects_drawn && !any_kind(models, {K::kRetailObject})) {
      return unread("--enclosed-cell", models,
                    "retail-object and render's --objects do; the terrain models are lit by the "
                    "landscape");
    }
    for (LightingModel& m : models) m.enclosed_cell = true;
  }
  return models;
}

}  // namespace aclight::cli
