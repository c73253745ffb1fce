// LightingModel presets and names (issue 2 "Lighting"; formulas in docs/lighting.md).
#include <array>

#include "aclight/lighting.hpp"
#include "lighting/lighting_detail.hpp"

namespace aclight {

namespace {

constexpr std::array<std::string_view, 6> kModelNames = {
    "retail-terrain", "retail-object", "seed", "legacy-terrain", "legacy-mesh", "legacy-sky",
};

}  // namespace

std::span<const std::string_view> lighting_model_names() {
  return kModelNames;
}

LightingModel LightingModel::preset(LightingModelKind kind) {
  LightingModel m;
  m.kind = kind;
  switch (kind) {
    case LightingModelKind::kRetailTerrain:
    case LightingModelKind::kRetailObject:
    case LightingModelKind::kLegacyMesh:
    case LightingModelKind::kLegacySky:
      // Retail has no floor on N·S (CLandBlockStruct::calc_lighting, docs/lighting.md
      // "retail-terrain", "How the older formulas differ from retail"); the legacy mesh and sky
      // formulas use max(·, 0). ndotl_floor is ignored by these kinds; keep the seed default for
      // clarity.
      break;
    case LightingModelKind::kSeed:
      m.ndotl_floor = 0.08f;
      // The retail object factor is 0.2 (docs/lighting.md "How the older formulas differ from
      // retail")
      m.sun_ambient_scale = 0.2f;
      break;
    case LightingModelKind::kLegacyTerrain:
      m.ndotl_floor = 0.08f;  // max(dot(N, -sun_dir), 0.08)
      break;
  }
  return m;
}

std::optional<LightingModel> LightingModel::from_name(std::string_view name) {
  for (std::size_t i = 0; i < kModelNames.size(); ++i) {
    if (kModelNames[i] == name) return preset(static_cast<LightingModelKind>(i));
  }
  return std::nullopt;
}

std::string_view LightingModel::name() const {
  return kModelNames[static_cast<std::size_t>(kind)];
}

LightingModel LightingModel::bake_cell_ambient(const LightingState& at_load) const {
  LightingModel m = *this;
  m.baked_cell_ambient = lighting_detail::legacy_cell_ambient(at_load);
  return m;
}

}  // namespace aclight
