// The player's and the server's settings `sky`, `light` and `render` take (docs/sky.md "Command
// line"): --environs N (CPlayerSystem::Handle_Admin__Environs, settled), --always-daylight
// (LScape::SetDay) and --enclosed-cell (CellManager::ChangePosition), and the model parameters
// of `light` and `render` (LightingModel, docs/lighting.md "Presets").
#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "aclight/lighting.hpp"
#include "aclight/result.hpp"
#include "aclight/sky.hpp"

namespace aclight::cli {

struct SettingsArgs {
  std::string environs;  // as typed; empty: none
  bool always_daylight = false;
  bool enclosed_cell = false;
};
void add_settings_options(CLI::App& app, SettingsArgs& args);
// Errors (kParse, naming the option): --environs not an integer, or an option that changes no
// lighting (sound-only or unknown).
Result<SnapshotSettings> to_settings(const SettingsArgs& args);
// {"environs": N, "always_daylight": bool, "enclosed_cell": bool}, for the --json outputs.
nlohmann::ordered_json settings_json(const SnapshotSettings& settings);

// --ndotl-floor F, --sun-ambient-scale F, --red-only-ambient on|off, --baked-ambient R,G,B.
struct ModelParamArgs {
  std::string ndotl_floor, sun_ambient_scale, red_only_ambient, baked_ambient;
};
void add_model_param_options(CLI::App& app, ModelParamArgs& args);
// `models` with the parameters set (and enclosed_cell from the settings). A parameter that none
// of the models reads is a usage error naming it and the models that do read it (kParse).
Result<std::vector<LightingModel>> apply_model_params(std::vector<LightingModel> models,
                                                      const ModelParamArgs& args,
                                                      const SnapshotSettings& settings,
                                                      bool objects_drawn = false);

}  // namespace aclight::cli
