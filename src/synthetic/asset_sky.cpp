// The synthetic sky meshes (aclight/synthetic_assets.hpp, docs/assets.md "Synthetic assets"),
// at the ids the builtin region's sky objects name. GameSky::CalcFrame turns a sky object about
// world +Y by −rotation (docs/sky.md), so the bodies sit on the +x (east) axis at rotation 0 and
// pass the zenith at 90; every polygon's front side faces the viewer at the origin.
#include <cmath>
#include <numbers>

#include "aclight/setup.hpp"
#include "synthetic/asset_builder.hpp"

namespace aclight {

namespace {

using synthetic::add;
using synthetic::cross;
using synthetic::Facing;
using synthetic::MeshBuilder;
using synthetic::normalized;
using synthetic::scale;
using synthetic::sub;
using synthetic::v3;

const Vec3 kViewer{0.0f, 0.0f, 0.0f};

// A square of half size `half` centred on `center`, perpendicular to the line of sight from the
// origin, z up; the texture's top row at the top, its first column on the viewer's left.
GfxObj billboard(std::uint32_t id, std::uint32_t surface, Vec3 center, float half) {
  const Vec3 d = normalized(center);
  const Vec3 right = scale(normalized(cross(d, v3(0, 0, 1))), half);
  const Vec3 up = scale(normalized(cross(right, d)), half);
  const Vec3 n = scale(d, -1.0f);
  MeshBuilder m;
  m.quad(add(sub(center, right), up), add(add(center, right), up), sub(add(center, right), up),
         sub(sub(center, right), up), n, 1.0f, 1.0f, 0, kViewer, Facing::kToward);
  return make_gfxobj(id, {surface}, m);
}

Vec3 on_sphere(float radius, float azimuth_deg, float elevation_deg) {
  const double a = azimuth_deg * std::numbers::pi / 180.0,
               e = elevation_deg * std::numbers::pi / 180.0;
  return v3(static_cast<float>(radius * std::cos(e) * std::cos(a)),
            static_cast<float>(radius * std::cos(e) * std::sin(a)),
            static_cast<float>(radius * std::sin(e)));
}

// A dome seen from inside: rings at the given elevations (first one 90 = the apex, one vertex),
// `segments` around; u = segment / segments · u_tiles, v from 0 at the apex to v_tiles at the
// last ring. Normals point inward. `stippling` non-zero makes retail wrap the texture.
GfxObj dome(std::uint32_t id, std::uint32_t surface, float radius, std::vector<float> elevations,
            int segments, float u_tiles, float v_tiles, std::uint8_t stippling) {
  MeshBuilder m;
  const float top = elevations.front(), bottom = elevations.back();
  std::vector<std::vector<std::uint16_t>> rings;
  for (float e : elevations) {
    std::vector<std::uint16_t> ring;
    const float v = (top - e) / (top - bottom) * v_tiles;
    const int n = e == 90.0f ? 1 : segments + 1;  // seam vertices repeated for the UV wrap
    for (int s = 0; s < n; ++s) {
      const Vec3 p = on_sphere(radius, 360.0f * s / segments, e);
      ring.push_back(m.vertex(p, scale(normalized(p), -1.0f),
                              Uv{n == 1 ? 0.5f * u_tiles : u_tiles * s / segments, v}));
    }
    rings.push_back(std::move(ring));
  }
  for (std::size_t r = 0; r + 1 < rings.size(); ++r) {
    for (int s = 0; s < segments; ++s) {
      const auto& a = rings[r];
      const auto& b = rings[r + 1];
      if (a.size() == 1) {
        m.polygon({a[0], b[s], b[s + 1]}, 0, kViewer, Facing::kToward, kSidesSingle, stippling);
      } else {
        m.polygon({a[s], b[s], b[s + 1], a[s + 1]}, 0, kViewer, Facing::kToward, kSidesSingle,
                  stippling);
      }
    }
  }
  return make_gfxobj(id, {surface}, m);
}

// An open cylinder of radius r from z0 (bottom) to z1, seen from inside, u tiled round it.
GfxObj band(std::uint32_t id, std::uint32_t surface, float r, float z0, float z1, int segments,
            float u_tiles) {
  MeshBuilder m;
  for (int s = 0; s < segments; ++s) {
    const Vec3 a = on_sphere(r, 360.0f * s / segments, 0.0f);
    const Vec3 b = on_sphere(r, 360.0f * (s + 1) / segments, 0.0f);
    const std::uint16_t i0 =
        m.vertex(v3(a.x, a.y, z1), normalized(scale(a, -1)), Uv{u_tiles * s / segments, 0});
    const std::uint16_t i1 =
        m.vertex(v3(b.x, b.y, z1), normalized(scale(b, -1)), Uv{u_tiles * (s + 1) / segments, 0});
    const std::uint16_t i2 =
        m.vertex(v3(b.x, b.y, z0), normalized(scale(b, -1)), Uv{u_tiles * (s + 1) / segments, 1});
    const std::uint16_t i3 =
        m.vertex(v3(a.x, a.y, z0), normalized(scale(a, -1)), Uv{u_tiles * s / segments, 1});
    m.polygon({i0, i1, i2, i3}, 0, kViewer, Facing::kToward, kSidesSingle, kStipplingPositive);
  }
  return make_gfxobj(id, {surface}, m);
}

// The cloud canopy of the size docs/sky.md quotes for retail's 0x01004C36: apex (0, 0, 780),
// inner ring (±5044.63, ±5044.63, 487.5), outer rim (±10087.7, ±10087.7, −400), UVs
// 2.5 + 0.0002·(x, y) (0.482 … 4.518, wrapped), faces looking down at the viewer.
GfxObj cloud_canopy() {
  MeshBuilder m;
  auto vertex = [&m](float x, float y, float z) {
    return m.vertex(v3(x, y, z), v3(0, 0, -1), Uv{2.5f + 0.0002f * x, 2.5f + 0.0002f * y});
  };
  const std::uint16_t apex = vertex(0.0f, 0.0f, 780.0f);
  static constexpr float kCorners[4][2] = {{1, 1}, {-1, 1}, {-1, -1}, {1, -1}};
  std::uint16_t inner[4], outer[4];
  for (int k = 0; k < 4; ++k)
    inner[k] = vertex(5044.63f * kCorners[k][0], 5044.63f * kCorners[k][1], 487.5f);
  for (int k = 0; k < 4; ++k)
    outer[k] = vertex(10087.7f * kCorners[k][0], 10087.7f * kCorners[k][1], -400.0f);
  for (int k = 0; k < 4; ++k) {
    const int n = (k + 1) % 4;
    m.polygon({apex, inner[k], inner[n]}, 0, kViewer, Facing::kToward, kSidesSingle,
              kStipplingPositive);
  }
  for (int k = 0; k < 4; ++k) {
    const int n = (k + 1) % 4;
    m.polygon({inner[k], outer[k], outer[n], inner[n]}, 0, kViewer, Facing::kToward, kSidesSingle,
              kStipplingPositive);
  }
  return make_gfxobj(kSynthCloudGfxObj, {synth_surface(kSynthTexClouds)}, m);
}

}  // namespace

void add_synthetic_sky(DatWriter& portal, const SyntheticAssetsOptions& options) {
  using synthetic::add_record;
  const GfxObj meshes[] = {
      // The sun at 2500 units, 600 across; the moons where the AABBs of docs/sky.md put them.
      billboard(kSynthSunGfxObj, synth_surface(kSynthTexSun), v3(2500.0f, 0.0f, 0.0f), 300.0f),
      billboard(kSynthAmberMoonGfxObj, synth_surface(kSynthTexAmberMoon),
                v3(1909.46f, 1874.78f, 0.0f), 130.0f),
      billboard(kSynthGreenMoonGfxObj, synth_surface(kSynthTexGreenMoon),
                v3(2066.82f, 553.0f, 0.0f), 259.0f),
      // The sky: a dome of radius 4000 down to 10° below the horizon, beyond the bodies.
      dome(kSynthSkyDomeGfxObj, synth_surface(kSynthTexSkyDome), 4000.0f, {90, 60, 30, 10, -10}, 16,
           1.0f, 1.0f, 0),
      band(kSynthSkyHorizonGfxObj, synth_surface(kSynthTexHorizon), 3800.0f, -300.0f, 500.0f, 16,
           4.0f),
      cloud_canopy(),
      dome(kSynthStarsGfxObj, synth_surface(kSynthTexStars), 3600.0f, {90, 45, 0}, 8, 4.0f, 2.0f,
           kStipplingPositive),
  };
  for (const GfxObj& g : meshes) add_record(portal, g.id, encode_gfxobj(g), options);
  Setup stars = make_simple_setup(kSynthStarsGfxObj);
  stars.id = kSynthStarsSetup;
  stars.radius = 3600.0f;
  stars.sorting_sphere = Sphere{Vec3{}, 3600.0f};
  stars.selection_sphere = stars.sorting_sphere;
  add_record(portal, stars.id, encode_setup(stars), options);
}

}  // namespace aclight
