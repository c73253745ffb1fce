// Cameras: the top-down orthographic view that fits the terrain exactly to the image, and a
// perspective view with the retail field of view (docs/gpu.md "Renderer (`gl.hpp`)"). AC space: +x
// east, +y north, +z up (docs/terrain.md); the view matrices map it to OpenGL eye space (−z
// forward).
#include <algorithm>
#include <cmath>

#include "aclight/gl_camera.hpp"
#include "aclight/gl_renderer.hpp"

namespace aclight {

namespace {

Vec3 sub(Vec3 a, Vec3 b) {
  return Vec3{a.x - b.x, a.y - b.y, a.z - b.z};
}
Vec3 cross(Vec3 a, Vec3 b) {
  return Vec3{a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
float dot(Vec3 a, Vec3 b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
Vec3 normalize(Vec3 v) {
  const float l = std::sqrt(dot(v, v));
  return Vec3{v.x / l, v.y / l, v.z / l};
}

Mat4 look_at_matrix(Vec3 eye, Vec3 target, Vec3 up) {
  const Vec3 f = normalize(sub(target, eye));
  const Vec3 s = normalize(cross(f, up));
  const Vec3 u = cross(s, f);
  Mat4 m = Mat4::identity();
  m.m[0] = s.x;
  m.m[4] = s.y;
  m.m[8] = s.z;
  m.m[1] = u.x;
  m.m[5] = u.y;
  m.m[9] = u.z;
  m.m[2] = -f.x;
  m.m[6] = -f.y;
  m.m[10] = -f.z;
  m.m[12] = -dot(s, eye);
  m.m[13] = -dot(u, eye);
  m.m[14] = dot(f, eye);
  return m;
}

Mat4 ortho(double l, double r, double b, double t, double n, double f) {
  Mat4 m = Mat4::identity();
  m.m[0] = static_cast<float>(2.0 / (r - l));
  m.m[5] = static_cast<float>(2.0 / (t - b));
  m.m[10] = static_cast<float>(-2.0 / (f - n));
  m.m[12] = static_cast<float>(-(r + l) / (r - l));
  m.m[13] = static_cast<float>(-(t + b) / (t - b));
  m.m[14] = static_cast<float>(-(f + n) / (f - n));
  return m;
}

Mat4 perspective_matrix(double fov_y, double aspect, double n, double f) {
  const double t = 1.0 / std::tan(fov_y / 2.0);
  Mat4 m;
  m.m[0] = static_cast<float>(t / aspect);
  m.m[5] = static_cast<float>(t);
  m.m[10] = static_cast<float>((f + n) / (n - f));
  m.m[11] = -1.0f;
  m.m[14] = static_cast<float>(2.0 * f * n / (n - f));
  return m;
}

}  // namespace

Camera Camera::top(float x0, float x1, float y0, float y1, float z_min, float z_max) {
  Camera c;
  // Eye space = scene space shifted down so the highest point sits 10 units below the eye:
  // looking along −z, x east and y north are the image's right and up.
  const float lift = z_max + 10.0f;
  c.view = Mat4::identity();
  c.view.m[14] = -lift;
  c.eye = Vec3{(x0 + x1) * 0.5f, (y0 + y1) * 0.5f, lift};
  c.proj = ortho(x0, x1, y0, y1, 1.0, static_cast<double>(lift) - z_min + 20.0);
  c.perspective = false;
  return c;
}

Camera Camera::top(const TerrainScene& scene) {
  const Bounds3& b = scene.bounds;
  return top(b.min.x, b.max.x, b.min.y, b.max.y, b.min.z, b.max.z);
}

Camera Camera::perspective_view(const TerrainScene& scene, float aspect) {
  const Bounds3& b = scene.bounds;
  const float w = b.max.x - b.min.x, h = b.max.y - b.min.y;
  const float size = std::max(w, h);
  // Eye just inside the south-west corner, above the highest point, looking north-east across
  // the terrain and slightly down, so the far side meets the sky (fogged, as retail fogs).
  const Vec3 target{b.min.x + 0.7f * w, b.min.y + 0.7f * h, b.min.z + 0.25f * (b.max.z - b.min.z)};
  const Vec3 eye{b.min.x + 0.15f * w, b.min.y + 0.15f * h, b.max.z + 25.0f + 0.01f * size};
  Camera c;
  c.view = look_at_matrix(eye, target, Vec3{0.0f, 0.0f, 1.0f});
  c.eye = eye;
  // Retail: D3DXMatrixPerspectiveFovLH(1.1781294 rad = 67.5°, aspect, 0.1, 4000) (docs/gpu.md
  // "Renderer (`gl.hpp`)"). The near plane is moved to 1.0 for depth precision; the far plane grows
  // with large scenes.
  c.proj = perspective_matrix(1.1781294, aspect, 1.0, std::max(4000.0, 4.0 * size));
  c.perspective = true;
  return c;
}

Camera Camera::look_at(Vec3 eye, Vec3 target, float fov_y_degrees, float aspect, float z_near,
                       float z_far) {
  Camera c;
  // z is up in the image unless the view is (nearly) vertical: then +y (north) is up, so a view
  // straight down has north up and east right, as the top view.
  const Vec3 f = normalize(sub(target, eye));
  const bool vertical = std::fabs(f.z) > 0.9999f;
  c.view = look_at_matrix(eye, target, vertical ? Vec3{0.0f, 1.0f, 0.0f} : Vec3{0.0f, 0.0f, 1.0f});
  c.eye = eye;
  c.proj = perspective_matrix(static_cast<double>(fov_y_degrees) * 0.0174532925199433, aspect,
                              z_near, z_far);
  c.perspective = true;
  return c;
}

}  // namespace aclight
