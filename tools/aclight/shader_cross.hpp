// The cross-compilation behind `aclight shaders --spirv/--hlsl/--msl` (docs/gpu.md "Exporting
// the shaders"): GLSL → SPIR-V with glslang's library (Debian glslang-dev), SPIR-V → HLSL or MSL
// with SPIRV-Cross's C library (Debian libspirv-cross-c-shared-dev).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "aclight/result.hpp"

namespace aclight::cli {

enum class CrossTarget : std::uint8_t { kHlsl, kMsl };

// glslang's process-wide state (its built-in symbol tables, made once and kept while this
// lives): hold one across the calls of glsl_to_spirv.
class GlslangProcess {
 public:
  GlslangProcess();
  ~GlslangProcess();
  GlslangProcess(const GlslangProcess&) = delete;
  GlslangProcess& operator=(const GlslangProcess&) = delete;
};

// One exported GLSL stage (complete, #version first) compiled to SPIR-V for Vulkan 1.0 under
// glslang's relaxed Vulkan rules: the loose uniforms become one block (gl_DefaultUniformBlock),
// uniform blocks and samplers get bindings in the order they are declared, and anything without
// a location gets one in declaration order (every varying of shaders/ has its own fixed one).
// `name` (e.g. "terrain.vert") labels the errors, which carry glslang's log.
Result<std::vector<std::uint32_t>> glsl_to_spirv(const GlslangProcess& process,
                                                 const std::string& source, bool fragment,
                                                 const std::string& name);

// SPIR-V → HLSL (shader model 5.0) or MSL (SPIRV-Cross's default version). MSL's entry point is
// renamed from `main` to `entry`, so every stage of every program can share one Metal library;
// HLSL's stays `main` (a Direct3D compiler takes it as its -E argument, one file per stage).
Result<std::string> spirv_to_source(const std::vector<std::uint32_t>& spirv, bool fragment,
                                    CrossTarget target, const std::string& entry,
                                    const std::string& name);

}  // namespace aclight::cli
