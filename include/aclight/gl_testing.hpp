// Test hooks of aclight_gl: what the parity and context tests need to look inside the renderer.
// Not for drawing pictures (aclight/gl.hpp is the renderer's API).
#pragma once

#include <span>
#include <vector>

#include "aclight/d3d_lighting.hpp"
#include "aclight/gl_context.hpp"
#include "aclight/gl_shaders.hpp"
#include "aclight/lighting.hpp"
#include "aclight/result.hpp"
#include "aclight/ubo.hpp"

namespace aclight {

// Per-vertex shader outputs captured by transform feedback (the parity tests): `lit` is the
// float colour of light_vertex, `bytes` its to_rgba8.
struct CapturedLighting {
  std::vector<Rgb> lit;
  std::vector<Rgba8> bytes;
};
// Runs the vertex stage of `kind` (kTerrain, kMesh or kMeshInstanced, with identity transforms
// and normals as given) over `normals` with `ubo` bound, and reads back its outputs.
Result<CapturedLighting> capture_vertex_lighting(GlContext& context, ProgramKind kind,
                                                 const ShaderVariant& variant,
                                                 const SceneLightingUbo& ubo,
                                                 std::span<const Vec3> normals);

// Runs the vertex stage of `kind` (kTerrain or kMesh, identity transforms) over `positions` with
// `ubo` bound, fog on and the eye at `eye`, and reads back v_fog, the per-vertex fog factor.
// Terrain vertices are drawn 0.01 below their position (zFightTerrainAdjust), and fogged there.
ACLIGHT_API Result<std::vector<float>> capture_vertex_fog(GlContext& context, ProgramKind kind,
                                                          const SceneLightingUbo& ubo, Vec3 eye,
                                                          std::span<const Vec3> positions);

// Runs the interior program's vertex stage over the vertices (identity transforms, normals as
// given) and reads back its float output v_d3d: the GPU's d3d_light_vertex. `baked` empty: the
// material's emissive; otherwise one baked colour per vertex.
ACLIGHT_API Result<std::vector<Rgb>> capture_d3d_lighting(
    GlContext& context, const HardwareLightingUbo& lights, const D3DMaterial& material,
    std::span<const Vec3> positions, std::span<const Vec3> normals, std::span<const Rgba8> baked);

// What the current context is, as the driver reports it (glGetIntegerv, eglGetCurrentSurface).
struct GlContextInfo {
  int major = 0, minor = 0;   // GL_MAJOR_VERSION, GL_MINOR_VERSION
  bool core_profile = false;  // GL_CONTEXT_PROFILE_MASK has GL_CONTEXT_CORE_PROFILE_BIT
  bool surfaceless = false;   // no EGL draw or read surface is bound
};
GlContextInfo gl_context_info(const GlContext& context);

}  // namespace aclight
