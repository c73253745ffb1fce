// The embedded GLSL programs of aclight_gl (shaders/, docs/gpu.md "Shaders"): which programs
// exist, their compile-time variants, and the sources as the driver gets them.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "aclight/gl_context.hpp"
#include "aclight/lighting.hpp"
#include "aclight/result.hpp"
#include "aclight/ubo.hpp"

namespace aclight {

enum class ProgramKind : std::uint8_t { kTerrain, kMesh, kMeshInstanced, kSky };
std::span<const ProgramKind> all_program_kinds();
std::string_view program_name(ProgramKind kind);  // "terrain", "mesh", "mesh_instanced", "sky"

// Compile-time variants of a program (the defines of shaders/lighting.glsl).
struct ShaderVariant {
  bool truncate_bytes = false;  // ACLIGHT_TRUNCATE_BYTES
  bool per_pixel = false;       // ACLIGHT_PER_PIXEL
  UboLayout layout = UboLayout::kB;
  friend bool operator==(const ShaderVariant&, const ShaderVariant&) = default;
};
// retail-terrain truncates to bytes before interpolation (docs/lighting.md "Bytes"); legacy-mesh
// lights per pixel; the other presets light per vertex in float.
ShaderVariant shader_variant_for(const LightingModel& model, UboLayout layout = UboLayout::kB);

// A stage's source as the driver gets it: the embedded file with its `#include "x"` lines
// replaced by the embedded x (recursively, once per file) and the variant's defines after
// #version. `fragment` selects the fragment stage, otherwise the vertex stage.
Result<std::string> shader_source(ProgramKind kind, bool fragment, const ShaderVariant& variant);
// The names of the embedded shader files (stages and includes).
std::vector<std::string> embedded_shader_names();

// Compiles and links a program on the current context; the error carries the driver's log.
Status check_program(GlContext& context, ProgramKind kind, const ShaderVariant& variant);

}  // namespace aclight
