// The embedded GLSL programs of aclight_gl (shaders/, docs/gpu.md "Shaders"): which programs
// exist, their compile-time variants, and the sources as the driver gets them.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "aclight/export.hpp"
#include "aclight/gl_context.hpp"
#include "aclight/lighting.hpp"
#include "aclight/result.hpp"
#include "aclight/ubo.hpp"

namespace aclight {

// kInterior: env cells and objects indoors, D3D hardware lights (interior.vert, docs/interior.md).
// kObject: objects and sky objects outdoors, D3D lighting with the sun (object.vert, docs/gpu.md).
enum class ProgramKind : std::uint8_t { kTerrain, kMesh, kMeshInstanced, kSky, kInterior, kObject };
ACLIGHT_API std::span<const ProgramKind> all_program_kinds();
// "terrain", "mesh", "mesh_instanced", "sky", "interior", "object"
ACLIGHT_API std::string_view program_name(ProgramKind kind);

// Compile-time variants of a program (the defines of shaders/lighting.glsl).
struct ShaderVariant {
  bool truncate_bytes = false;  // ACLIGHT_TRUNCATE_BYTES
  bool per_pixel = false;       // ACLIGHT_PER_PIXEL
  UboLayout layout = UboLayout::kB;
  friend bool operator==(const ShaderVariant&, const ShaderVariant&) = default;
};
// retail-terrain truncates to bytes before interpolation (docs/lighting.md "Bytes"); legacy-mesh
// lights per pixel; the other presets light per vertex in float.
ACLIGHT_API ShaderVariant shader_variant_for(const LightingModel& model,
                                             UboLayout layout = UboLayout::kB);

// A stage's source as the driver gets it: the embedded file with its `#include "x"` lines
// replaced by the embedded x (recursively, once per file) and the variant's defines after
// #version. `fragment` selects the fragment stage, otherwise the vertex stage.
ACLIGHT_API Result<std::string> shader_source(ProgramKind kind, bool fragment,
                                              const ShaderVariant& variant);
// The names of the embedded shader files (stages and includes).
ACLIGHT_API std::vector<std::string> embedded_shader_names();

// Compiles and links a program on the current context; the error carries the driver's log.
ACLIGHT_API Status check_program(GlContext& context, ProgramKind kind,
                                 const ShaderVariant& variant);

}  // namespace aclight
