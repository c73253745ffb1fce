// Interiors on the GPU (library aclight_gl): the interior program (shaders/interior.vert with
// shaders/d3d_lighting.glsl) drawing env-cell walls with their baked colour as the emissive and
// objects with their material, lit by the device's hardware lights. The parity tests' capture
// of its vertex stage is in gl_testing.hpp. docs/interior.md "GLSL".
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "aclight/d3d_lighting.hpp"
#include "aclight/export.hpp"
#include "aclight/gl_camera.hpp"
#include "aclight/gl_context.hpp"
#include "aclight/image.hpp"
#include "aclight/result.hpp"

namespace aclight {

// One draw of the interior program.
struct InteriorDraw {
  std::span<const Vec3> positions;  // in the lights' frame (the model matrix is the identity)
  std::span<const Vec3> normals;
  // Baked static-light colours, one per vertex: the emissive of an env cell. Empty: an object,
  // whose emissive is material.emissive.
  std::span<const Rgba8> baked;
  std::span<const std::uint32_t> indices;  // triangles
  D3DMaterial material;                    // resolved sources (object_material or part material)
  Vec3 albedo{1.0f, 1.0f, 1.0f};           // stands in for the texture (MODULATE)
  HardwareLightingUbo lights;              // the device state for this draw
};

// Draws `draws` in order (depth-tested, no culling) into a width × height image cleared to
// `clear`, rows top to bottom. Sizes: 1..16384.
ACLIGHT_API Result<RgbaImage> render_interior(GlContext& context,
                                              std::span<const InteriorDraw> draws,
                                              const Camera& camera, int width, int height,
                                              Color8 clear = Color8{0, 0, 0, 255});

}  // namespace aclight
