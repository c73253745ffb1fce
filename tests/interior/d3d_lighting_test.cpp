// D3D9 fixed-function lighting as retail sets it up indoors: the world ambient with the red-only
// switch, config_hardware_light, the material sources and the per-vertex formula, against
// hand-worked values (docs/interior.md "Hardware lights").
#include "aclight/d3d_lighting.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

TEST(WorldAmbient, EnclosedCellRedOnlyAndAll) {
  // SetWorldAmbientLight(0.2f, 0xFFFFFFFF): v = (1, 1, 1); red only: v.r = f(1·0.2f) = 0.2f;
  // q(0.2f) = trunc(0.2000000030·255 + 0.5) = trunc(51.50000076) = 51; q(1) = 255.
  EXPECT_EQ(enclosed_cell_ambient(), (Color8{51, 255, 255, 255}));
  EXPECT_EQ(enclosed_cell_ambient(true), (Color8{51, 255, 255, 255}));
  EXPECT_EQ(enclosed_cell_ambient(false), (Color8{51, 51, 51, 255}));
}

TEST(WorldAmbient, OutdoorColourAndRounding) {
  // Colour (230, 230, 255), intensity 0.51: red = f(f(230·f255)·0.51) = 0.46 → q: 0.46·255 + 0.5
  // = 117.8 → 117 (docs/lighting.md's table); green, blue stay 230/255 → q = 230, 255.
  EXPECT_EQ(set_world_ambient_light(0.51f, Color8{230, 230, 255, 255}),
            (Color8{117, 230, 255, 255}));
  EXPECT_EQ(set_world_ambient_light(0.51f, Color8{230, 230, 255, 255}, false),
            (Color8{117, 117, 130, 255}));
  // v ≥ 1 saturates (128/255·4 = 2.0); v = 0 gives 0.
  EXPECT_EQ(set_world_ambient_light(4.0f, Color8{128, 0, 0, 255}).r, 255);
  EXPECT_EQ(set_world_ambient_light(0.0f, Color8{128, 0, 0, 255}).r, 0);
}

TEST(HardwareLight, ConfigFromAStaticLight) {
  StaticLight l;
  l.type = LightType::kPoint;
  l.position = Vec3{1, 2, 3};
  l.color = Vec3{1.0f, 0.6f, 0.3f};
  l.intensity = 2.0f;
  l.falloff = 5.0f;
  l.cone_angle = 0.5f;
  const HardwareLight h = config_hardware_light(l);
  EXPECT_EQ(h.type, D3DLightType::kPoint);
  // Colour bytes trunc(255) = 255, trunc(153.0000061) = 153, trunc(76.5000030) = 76; back
  // through f255: 1, 0.6 (153·f255 = 0.6000000), 76·f255 = 0.2980392; × 2.
  EXPECT_EQ(h.diffuse.x, 2.0f);
  EXPECT_NEAR(h.diffuse.y, 1.2f, 1e-6f);
  EXPECT_NEAR(h.diffuse.z, 0.5960784f, 1e-6f);
  EXPECT_EQ(h.range, 7.5f);  // 5 × 1.5
  EXPECT_EQ(h.attenuation0, 0.0f);
  EXPECT_EQ(h.attenuation1, 1.0f);
  EXPECT_EQ(h.attenuation2, 0.0f);
  EXPECT_EQ(h.theta, 0.5f);
  EXPECT_EQ(h.phi, 0.5f);
  EXPECT_EQ(h.position, (Vec3{1, 2, 3}));
  l.type = LightType::kDirectional;
  EXPECT_EQ(config_hardware_light(l).type, D3DLightType::kDirectional);
  l.type = LightType::kSpot;
  EXPECT_EQ(config_hardware_light(l).type, D3DLightType::kSpot);
  // A colour above 1 keeps the low byte of the truncation: 1.5·255 = 382.5 → 382 → 126.
  l.color = Vec3{1.5f, 0.0f, 0.0f};
  l.intensity = 1.0f;
  EXPECT_NEAR(config_hardware_light(l).diffuse.x, 126.0f / 255.0f, 1e-6f);
}

D3DLightingState one_light(const HardwareLight& h, Color8 ambient = Color8{0, 0, 0, 255}) {
  D3DLightingState s;
  s.ambient = ambient;
  s.lights[0] = h;
  return s;
}

HardwareLight point_light(Vec3 at, Vec3 diffuse, float range) {
  HardwareLight h;
  h.type = D3DLightType::kPoint;
  h.position = at;
  h.diffuse = diffuse;
  h.range = range;
  return h;
}

Rgb lit(const D3DLightingState& s, Vec3 p, Vec3 n, const D3DMaterial& m = D3DMaterial{}) {
  return d3d_light_vertex(HardwareLightingUbo::build(s), m, p, n);
}

TEST(D3DLighting, PointLightIsOneOverDistanceInsideRange) {
  // Light 2 above a vertex facing it, diffuse (1, 0.5, 0.25), range 7.5: N·L = 1, atten = 1/2:
  // (0.5, 0.25, 0.125), all exact.
  const auto s = one_light(point_light(Vec3{0, 0, 2}, Vec3{1.0f, 0.5f, 0.25f}, 7.5f));
  EXPECT_EQ(lit(s, Vec3{}, Vec3{0, 0, 1}), (Rgb{0.5f, 0.25f, 0.125f}));
  // The light 4 above and 3 to the side: d = 5, N·L = 4/5, atten 1/5: 0.16 in red.
  const auto s2 = one_light(point_light(Vec3{3, 0, 4}, Vec3{1, 1, 1}, 7.5f));
  EXPECT_NEAR(lit(s2, Vec3{}, Vec3{0, 0, 1}).r, 0.16f, 1e-7f);
  // Exactly at the range: lit (d <= range), 1/7.5; beyond: nothing.
  const auto s3 = one_light(point_light(Vec3{0, 0, 7.5f}, Vec3{1, 1, 1}, 7.5f));
  EXPECT_NEAR(lit(s3, Vec3{}, Vec3{0, 0, 1}).r, 1.0f / 7.5f, 1e-7f);
  const auto s4 = one_light(point_light(Vec3{0, 0, 7.6f}, Vec3{1, 1, 1}, 7.5f));
  EXPECT_EQ(lit(s4, Vec3{}, Vec3{0, 0, 1}).r, 0.0f);
  // Facing away: nothing; a non-unit normal is normalised first (NORMALIZENORMALS).
  EXPECT_EQ(lit(s, Vec3{}, Vec3{0, 0, -1}).r, 0.0f);
  EXPECT_EQ(lit(s, Vec3{}, Vec3{0, 0, 3}), (Rgb{0.5f, 0.25f, 0.125f}));
  // A vertex on the light itself (d = 0) gets nothing from it rather than 1/0.
  EXPECT_EQ(lit(s, Vec3{0, 0, 2}, Vec3{0, 0, 1}).r, 0.0f);
}

TEST(D3DLighting, AmbientEmissiveAndClamp) {
  // The enclosed-cell ambient (51, 255, 255) with Ma = 1 gives (0.2, 1, 1) before any light;
  // with the light above, red 0.2 + 0.5 = 0.7, green and blue saturate at 1.
  const auto s =
      one_light(point_light(Vec3{0, 0, 2}, Vec3{1.0f, 0.5f, 0.25f}, 7.5f), enclosed_cell_ambient());
  const Rgb c = lit(s, Vec3{}, Vec3{0, 0, 1});
  EXPECT_NEAR(c.r, 0.2f + 0.5f, 1e-6f);
  EXPECT_EQ(c.g, 1.0f);
  EXPECT_EQ(c.b, 1.0f);
  // A baked env-cell vertex: emissive = baked/255, added before the clamp.
  D3DLightingState dark;  // ambient 0, no light
  const Rgb e = lit(dark, Vec3{}, Vec3{0, 0, 1}, baked_cell_material(Rgba8{44, 26, 13, 255}));
  EXPECT_EQ(std::lround(e.r * 255.0f), 44);
  EXPECT_EQ(std::lround(e.g * 255.0f), 26);
  EXPECT_EQ(std::lround(e.b * 255.0f), 13);
  // Material diffuse scales the lights, material ambient the ambient, luminosity adds.
  D3DMaterial m = object_material(0.25f, 0.5f);
  m.diffuse = Vec3{0.5f, 0.5f, 0.5f};
  m.ambient = Vec3{0.0f, 0.5f, 0.0f};
  EXPECT_EQ(m.alpha, 0.5f);
  const Rgb o = lit(s, Vec3{}, Vec3{0, 0, 1}, m);
  EXPECT_NEAR(o.r, 0.25f + 0.0f + 0.5f * 0.5f, 1e-6f);  // Me + Ma·0.2 + Md·0.5
  EXPECT_NEAR(o.g, 0.25f + 0.5f + 0.5f * 0.25f, 1e-6f);
  EXPECT_NEAR(o.b, 0.25f + 0.0f + 0.5f * 0.125f, 1e-6f);
}

TEST(D3DLighting, DirectionalAndSpot) {
  // Directional: D3D's Direction is the way the light travels; (0, 0, −1) lights an upward
  // normal fully and (0, 0.6, −0.8) by 0.8.
  HardwareLight dir;
  dir.type = D3DLightType::kDirectional;
  dir.direction = Vec3{0, 0, -2};  // normalised by the device
  dir.diffuse = Vec3{1, 1, 1};
  EXPECT_EQ(lit(one_light(dir), Vec3{}, Vec3{0, 0, 1}).r, 1.0f);
  EXPECT_NEAR(lit(one_light(dir), Vec3{}, Vec3{0, 0.6f, 0.8f}).r, 0.8f, 1e-7f);
  EXPECT_EQ(lit(one_light(dir), Vec3{}, Vec3{0, 0, -1}).r, 0.0f);
  // Spot with theta = phi = 1 rad (cos 0.5 = 0.8776): 4 above, pointing down. A vertex under it
  // (rho = 1) gets 1/4; one 4 to the side (angle 45°, rho = 0.7071 < 0.8776) nothing.
  StaticLight sl;
  sl.type = LightType::kSpot;
  sl.position = Vec3{0, 0, 4};
  sl.direction = Vec3{0, 0, -1};
  sl.falloff = 10.0f;
  sl.cone_angle = 1.0f;
  const auto s = one_light(config_hardware_light(sl));
  EXPECT_NEAR(lit(s, Vec3{}, Vec3{0, 0, 1}).r, 0.25f, 1e-7f);
  EXPECT_EQ(lit(s, Vec3{4, 0, 0}, Vec3{0, 0, 1}).r, 0.0f);
  // Inside the cone but off-axis: 0.3 to the side, d = 4.0112, N·L = 4/d, atten 1/d.
  const float d = std::sqrt(16.09f);
  EXPECT_NEAR(lit(s, Vec3{0.3f, 0, 0}, Vec3{0, 0, 1}).r, 4.0f / d / d, 1e-6f);
}

TEST(D3DLighting, SlotsAddUpInOrderAndOffSlotsLightNothing) {
  D3DLightingState s;
  s.lights[2] = point_light(Vec3{0, 0, 2}, Vec3{0.25f, 0, 0}, 7.5f);  // 0.125 red
  s.lights[7] = point_light(Vec3{0, 0, 4}, Vec3{0, 1.0f, 0}, 7.5f);   // 0.25 green
  EXPECT_EQ(lit(s, Vec3{}, Vec3{0, 0, 1}), (Rgb{0.125f, 0.25f, 0.0f}));
  const HardwareLightingUbo u = HardwareLightingUbo::build(s);
  EXPECT_EQ(u.lights[0].direction_type.w, 0.0f);
  EXPECT_EQ(u.lights[2].direction_type.w, 1.0f);
  EXPECT_EQ(u.ambient.w, 1.0f);
}

TEST(D3DLighting, UboLayoutIsStd140) {
  EXPECT_EQ(offsetof(HardwareLightingUbo, lights), 16u);
  EXPECT_EQ(sizeof(HardwareLightSlot), 80u);
  EXPECT_EQ(offsetof(HardwareLightSlot, direction_type), 16u);
  EXPECT_EQ(offsetof(HardwareLightSlot, diffuse), 32u);
  EXPECT_EQ(offsetof(HardwareLightSlot, attenuation), 48u);
  EXPECT_EQ(offsetof(HardwareLightSlot, spot), 64u);
  EXPECT_EQ(sizeof(HardwareLightingUbo), 656u);
}

TEST(D3DLighting, BatchMatchesPerVertex) {
  D3DLightingState s;
  s.ambient = enclosed_cell_ambient(false);
  s.lights[0] = point_light(Vec3{0, 0, 2}, Vec3{1.0f, 0.5f, 0.25f}, 7.5f);
  const HardwareLightingUbo u = HardwareLightingUbo::build(s);
  const std::vector<Vec3> p = {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}};
  const std::vector<Vec3> n = {Vec3{0, 0, 1}, Vec3{0, 0, 1}, Vec3{1, 0, 0}};
  const std::vector<Rgba8> baked = {Rgba8{10, 20, 30, 255}, Rgba8{0, 0, 0, 255},
                                    Rgba8{255, 255, 255, 255}};
  std::vector<Rgb> out(3);
  d3d_light_vertices(u, D3DMaterial{}, p, n, baked, out);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(out[i], d3d_light_vertex(u, baked_cell_material(baked[i]), p[i], n[i])) << i;
  }
  d3d_light_vertices(u, D3DMaterial{}, p, n, {}, out);
  EXPECT_EQ(out[0], d3d_light_vertex(u, D3DMaterial{}, p[0], n[0]));
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
