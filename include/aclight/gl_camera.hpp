// Matrices and cameras of the renderer (docs/gpu.md "Cameras"). AC space: +x east, +y north,
// +z up; the view matrices map it to OpenGL eye space (−z forward).
#pragma once

#include <array>

#include "aclight/export.hpp"
#include "aclight/types.hpp"

namespace aclight {

// Column-major 4×4 matrix (OpenGL convention: m[4·col + row]).
struct ACLIGHT_API Mat4 {
  std::array<float, 16> m{};
  static Mat4 identity();
};
ACLIGHT_API Mat4 operator*(const Mat4& a, const Mat4& b);
ACLIGHT_API Mat4 inverse(const Mat4& a);

struct Bounds3 {
  Vec3 min, max;
};

struct TerrainScene;  // aclight/gl_renderer.hpp

struct ACLIGHT_API Camera {
  Mat4 view;
  Mat4 proj;
  Vec3 eye;
  bool perspective = false;
  // Orthographic, looking straight down (north up, east right), mapping [x0, x1] × [y0, y1]
  // (scene units) exactly onto the image.
  static Camera top(float x0, float x1, float y0, float y1, float z_min, float z_max);
  // `top` over the scene's x/y extent: the terrain fits the image exactly, edge to edge.
  static Camera top(const TerrainScene& scene);
  // A perspective view from the south-west, above the terrain, looking at its centre, with the
  // retail vertical field of view 67.5° (the projection of Render::SetFOV, docs/gpu.md).
  static Camera perspective_view(const TerrainScene& scene, float aspect);
  // A perspective camera at `eye` looking at `target` (AC axes, z up) with vertical field of
  // view `fov_y_degrees` (retail: 67.5) and planes at z_near, z_far. The image's up is +z, or
  // +y (north) when the view is within 0.8° of vertical. `eye` and `target` must differ.
  static Camera look_at(Vec3 eye, Vec3 target, float fov_y_degrees, float aspect,
                        float z_near = 0.1f, float z_far = 4000.0f);
};

}  // namespace aclight
