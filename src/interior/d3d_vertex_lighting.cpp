// The D3D9 fixed-function per-vertex colour, CPU reference (docs/interior.md "Hardware
// lights"): the documented D3D formula in float, in the operation order of the header, which
// shaders/d3d_lighting.glsl writes out the same way. No multiply-add is fused
// (-ffp-contract=off).
#include <algorithm>
#include <cassert>
#include <cmath>

#include "aclight/d3d_lighting.hpp"

namespace aclight {

namespace {

// a.x*b.x + (a.y*b.y + a.z*b.z): GLSL dot() as llvmpipe evaluates it (docs/gpu.md).
float dot3(float ax, float ay, float az, float bx, float by, float bz) {
  return ax * bx + (ay * by + az * bz);
}

float clamp01(float c) {
  c = c > 0.0f ? c : 0.0f;  // NaN → 0
  return c < 1.0f ? c : 1.0f;
}

}  // namespace

Rgb d3d_light_vertex(const HardwareLightingUbo& u, const D3DMaterial& m, Vec3 p, Vec3 n) {
  // NORMALIZENORMALS = 1.
  const float nn = dot3(n.x, n.y, n.z, n.x, n.y, n.z);
  const float len = std::sqrt(nn);
  float nx = 0.0f, ny = 0.0f, nz = 0.0f;
  if (len > 0.0f) {
    nx = n.x / len;
    ny = n.y / len;
    nz = n.z / len;
  }
  // Emissive plus material ambient × the global ambient (the lights' own ambient is 0).
  float c[3] = {m.emissive.x + m.ambient.x * u.ambient.x, m.emissive.y + m.ambient.y * u.ambient.y,
                m.emissive.z + m.ambient.z * u.ambient.z};
  const float md[3] = {m.diffuse.x, m.diffuse.y, m.diffuse.z};
  for (const HardwareLightSlot& s : u.lights) {
    const int type = static_cast<int>(s.direction_type.w);
    if (type == 0) continue;
    float lx, ly, lz, att;
    if (type == static_cast<int>(D3DLightType::kDirectional)) {
      lx = -s.direction_type.x;
      ly = -s.direction_type.y;
      lz = -s.direction_type.z;
      att = 1.0f;
    } else {
      const float vx = s.position_range.x - p.x;
      const float vy = s.position_range.y - p.y;
      const float vz = s.position_range.z - p.z;
      const float d2 = dot3(vx, vy, vz, vx, vy, vz);
      const float d = std::sqrt(d2);
      if (!(d <= s.position_range.w) || !(d > 0.0f)) continue;
      lx = vx / d;
      ly = vy / d;
      lz = vz / d;
      att = 1.0f / ((s.attenuation.x + s.attenuation.y * d) + s.attenuation.z * d2);
    }
    const float ndl = dot3(nx, ny, nz, lx, ly, lz);
    if (!(ndl > 0.0f)) continue;
    float spot = 1.0f;
    if (type == static_cast<int>(D3DLightType::kSpot)) {
      const float rho =
          -dot3(s.direction_type.x, s.direction_type.y, s.direction_type.z, lx, ly, lz);
      if (rho > s.spot.x) {
        spot = 1.0f;
      } else if (rho <= s.spot.y) {
        spot = 0.0f;
      } else {
        spot = std::pow((rho - s.spot.y) / (s.spot.x - s.spot.y), s.attenuation.w);
      }
      if (!(spot > 0.0f)) continue;
    }
    const float f = (ndl * att) * spot;
    c[0] += (md[0] * s.diffuse.x) * f;
    c[1] += (md[1] * s.diffuse.y) * f;
    c[2] += (md[2] * s.diffuse.z) * f;
  }
  return Rgb{clamp01(c[0]), clamp01(c[1]), clamp01(c[2])};
}

void d3d_light_vertices(const HardwareLightingUbo& lights, const D3DMaterial& material,
                        std::span<const Vec3> positions, std::span<const Vec3> normals,
                        std::span<const Rgba8> baked, std::span<Rgb> out) {
  assert(positions.size() == out.size() && normals.size() == out.size());
  assert(baked.empty() || baked.size() == out.size());
  const std::size_t count = std::min(positions.size(), std::min(normals.size(), out.size()));
  for (std::size_t i = 0; i < count; ++i) {
    const D3DMaterial m = i < baked.size() ? baked_cell_material(baked[i], material) : material;
    out[i] = d3d_light_vertex(lights, m, positions[i], normals[i]);
  }
}

}  // namespace aclight
