// The static-light bake, scalar reference (D3DPolyRender::SetStaticLightingVertexColors and
// calc_point_light; docs/interior.md "The static-light bake"). Retail runs on the x87 stack in
// double precision (53-bit mantissa, round to nearest) and rounds to float only where it stores
// a float; here double is IEEE double on SSE2 (the same results, barring x87's wider exponent
// range, which no finite light or vertex reaches) and every store to float is a static_cast,
// at exactly the points the header lists. The build has -ffp-contract=off: nothing is fused.
#include <algorithm>
#include <cmath>

#include "aclight/static_light_bake.hpp"
#include "interior/bake_detail.hpp"

namespace aclight {

namespace bake_detail {

std::vector<BakeLight> prepare_lights(std::span<const StaticLight> lights, const BakeOptions& o) {
  std::vector<BakeLight> out;
  out.reserve(lights.size());
  for (const StaticLight& l : lights) {
    if (l.type == LightType::kPoint) {
      // range = float(falloff × static_light_factor): product in double, stored to float.
      const float range =
          static_cast<float>(static_cast<double>(l.falloff) * o.static_light_factor);
      out.push_back(BakeLight{BakeLight::kPoint, l.position.x, l.position.y, l.position.z,
                              l.color.x, l.color.y, l.color.z, l.intensity, range});
    } else if (l.type == LightType::kDirectional) {
      out.push_back(BakeLight{BakeLight::kDirectional, l.direction.x, l.direction.y, l.direction.z,
                              l.color.x, l.color.y, l.color.z, l.intensity, 0.0f});
    }
    // Spot lights (and any other type) are ignored by the bake.
  }
  return out;
}

void bake_vertex(const BakeLight* lights, std::size_t count, Vec3 p, Vec3 n, float rgb[3]) {
  // r = g = b = 0 (floats): each sum below is formed in double and stored back to float.
  float acc[3] = {0.0f, 0.0f, 0.0f};
  const double nx = n.x, ny = n.y, nz = n.z;
  for (std::size_t i = 0; i < count; ++i) {
    const BakeLight& l = lights[i];
    const double col[3] = {l.r, l.g, l.b};
    if (l.kind == BakeLight::kDirectional) {
      // k = L_dir·N in double; if k > 0 each channel gets colour·(k·intensity), no clamp.
      const double k = (static_cast<double>(l.x) * nx + static_cast<double>(l.y) * ny) +
                       static_cast<double>(l.z) * nz;
      if (k > 0.0) {
        const double ki = k * static_cast<double>(l.intensity);
        for (int c = 0; c < 3; ++c)
          acc[c] = static_cast<float>(static_cast<double>(acc[c]) + col[c] * ki);
      }
      continue;
    }
    // D = Lpos − Vpos, a float vector (each difference rounded to float) [inferred store].
    const float dx = static_cast<float>(static_cast<double>(l.x) - p.x);
    const float dy = static_cast<float>(static_cast<double>(l.y) - p.y);
    const float dz = static_cast<float>(static_cast<double>(l.z) - p.z);
    // dist² = Dz² + Dy² + Dx² in double, stored to float; dist = float(sqrt(dist²)).
    const float dist2 =
        static_cast<float>((static_cast<double>(dz) * dz + static_cast<double>(dy) * dy) +
                           static_cast<double>(dx) * dx);
    const float dist = static_cast<float>(std::sqrt(static_cast<double>(dist2)));
    if (!(dist < l.range)) continue;
    // s = (N·D + 0.5·dist)·(1/1.5), the wrap term, in double.
    const double nd = (nx * dx + ny * dy) + nz * dz;
    const double s = (nd + kWrapBias * static_cast<double>(dist)) * kWrapScale;
    if (!(s > 0.0)) continue;
    // a = s/dist when dist² ≤ 1, else s/(dist²·dist) (the product of two floats is exact).
    const double den = dist2 <= 1.0f ? static_cast<double>(dist)
                                     : static_cast<double>(dist2) * static_cast<double>(dist);
    const double a = s / den;
    // w = a·((1 − dist/range)·intensity).
    const double fade = 1.0 - static_cast<double>(dist) / static_cast<double>(l.range);
    const double w = a * (fade * static_cast<double>(l.intensity));
    // Per channel: add min(w·colour, colour) (the per-light clamp); NaN w·colour gives colour.
    for (int c = 0; c < 3; ++c) {
      const double t = w * col[c];
      const double m = t < col[c] ? t : col[c];
      acc[c] = static_cast<float>(static_cast<double>(acc[c]) + m);
    }
  }
  rgb[0] = acc[0];
  rgb[1] = acc[1];
  rgb[2] = acc[2];
}

}  // namespace bake_detail

Rgb bake_static_light_vertex_float(Vec3 position, Vec3 normal, std::span<const StaticLight> lights,
                                   const BakeOptions& options) {
  const auto prepared = bake_detail::prepare_lights(lights, options);
  float rgb[3];
  bake_detail::bake_vertex(prepared.data(), prepared.size(), position, normal, rgb);
  return Rgb{rgb[0], rgb[1], rgb[2]};
}

Rgba8 bake_static_light_vertex(Vec3 position, Vec3 normal, std::span<const StaticLight> lights,
                               const BakeOptions& options) {
  // Clamp to [0, 1] and truncate: 0xFF | trunc(r·255) | trunc(g·255) | trunc(b·255). to_byte
  // computes trunc(double(c)·255) exactly (docs/lighting.md "Bytes").
  return to_rgba8(bake_static_light_vertex_float(position, normal, lights, options));
}

void bake_static_lights_scalar(std::span<const Vec3> positions, std::span<const Vec3> normals,
                               std::span<const StaticLight> lights, std::span<Rgba8> out,
                               const BakeOptions& options) {
  const auto prepared = bake_detail::prepare_lights(lights, options);
  const std::size_t n = std::min({positions.size(), normals.size(), out.size()});
  for (std::size_t i = 0; i < n; ++i) {
    float rgb[3];
    bake_detail::bake_vertex(prepared.data(), prepared.size(), positions[i], normals[i], rgb);
    out[i] = to_rgba8(Rgb{rgb[0], rgb[1], rgb[2]});
  }
}

}  // namespace aclight
