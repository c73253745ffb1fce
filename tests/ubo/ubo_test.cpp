// SceneLightingUbo (issue 5): std140 byte offsets, Layout A/B packing, per-frame ambient.
#include "aclight/ubo.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstring>

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

AtmosphereSnapshot noonish(float amb_bright) {
  AtmosphereSnapshot s;
  s.amb_bright = amb_bright;
  s.amb_color_raw = Color8{200, 100, 255, 255};
  s.sun = Vec3{0.3f, -0.4f, 0.8f};
  s.dir_bright = std::sqrt(0.3f * 0.3f + 0.4f * 0.4f + 0.8f * 0.8f);
  s.dir_color_raw = Color8{255, 240, 200, 255};
  s.fog = FogState{true, 10.0f, 400.0f, Color8{23, 23, 40, 255}};
  s.fog_on = true;
  return s;
}

TEST(SceneLightingUboTests, Std140Offsets) {
  // std140: vec4 at 0; an array of structs of two vec4 has stride 32 starting at 16; the scalars
  // after it pack at 272, 276, 280, 284; the next vec4s align to 16 (288, 304); size 320.
  EXPECT_EQ(offsetof(SceneLightingUbo, cell_ambient), 0u);
  EXPECT_EQ(offsetof(SceneLightingUbo, lights), 16u);
  EXPECT_EQ(sizeof(SceneLight), 32u);
  EXPECT_EQ(offsetof(SceneLight, dir_and_range), 0u);
  EXPECT_EQ(offsetof(SceneLight, color_and_intensity), 16u);
  EXPECT_EQ(offsetof(SceneLightingUbo, ndotl_floor), 272u);
  EXPECT_EQ(offsetof(SceneLightingUbo, ceiling), 276u);
  EXPECT_EQ(offsetof(SceneLightingUbo, light_count), 280u);
  EXPECT_EQ(offsetof(SceneLightingUbo, layout), 284u);
  EXPECT_EQ(offsetof(SceneLightingUbo, fog_color), 288u);
  EXPECT_EQ(offsetof(SceneLightingUbo, fog_params), 304u);
  EXPECT_EQ(sizeof(SceneLightingUbo), 320u);
  // Every light slot's two vec4s, by address.
  SceneLightingUbo u;
  const auto* base = reinterpret_cast<const unsigned char*>(&u);
  for (int i = 0; i < kMaxLights; ++i) {
    EXPECT_EQ(reinterpret_cast<const unsigned char*>(&u.lights[i].dir_and_range) - base,
              16 + 32 * i);
    EXPECT_EQ(reinterpret_cast<const unsigned char*>(&u.lights[i].color_and_intensity) - base,
              32 + 32 * i);
  }
  // The vec4 components are consecutive floats.
  EXPECT_EQ(reinterpret_cast<const unsigned char*>(&u.cell_ambient.w) - base, 12);
}

TEST(SceneLightingUboTests, AmbientScalesWithAmbBright) {
  // Retail terrain: ambient = L·A/255 per channel, formed per frame. Halving L halves each
  // channel exactly (a power-of-two scale of the same exact product, rounded once).
  const LightingModel model = LightingModel::preset(LightingModelKind::kRetailTerrain);
  const SceneLightingUbo half = SceneLightingUbo::build(noonish(0.5f), model);
  const SceneLightingUbo full = SceneLightingUbo::build(noonish(1.0f), model);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NE(full.cell_ambient[c], 0.0f);
    EXPECT_EQ(half.cell_ambient[c], full.cell_ambient[c] * 0.5f) << c;
  }
  // By hand (python3, float32 via struct): float(1.0·200·f255) = 0.7843137979507446 and
  // float(0.5·200·f255) = 0.3921568989753723; blue 255 → 1.0 and 0.5.
  EXPECT_EQ(full.cell_ambient.x, 0.7843137979507446f);
  EXPECT_EQ(half.cell_ambient.x, 0.3921568989753723f);
  EXPECT_EQ(full.cell_ambient.z, 1.0f);
  EXPECT_EQ(half.cell_ambient.z, 0.5f);
}

TEST(SceneLightingUboTests, LayoutBPacksTheFrame) {
  const AtmosphereSnapshot snap = noonish(0.4f);
  const LightingModel model = LightingModel::preset(LightingModelKind::kRetailTerrain);
  const SceneLightingUbo u = SceneLightingUbo::build(snap, model);
  // Retail terrain dots N with S itself (not normalised) and scales by C/255
  // (CLandBlockStruct::calc_lighting, docs/lighting.md "retail-terrain").
  EXPECT_EQ(u.lights[0].dir_and_range, (Std140Vec4{0.3f, -0.4f, 0.8f, 0.0f}));
  EXPECT_EQ(u.lights[0].color_and_intensity.x, 1.0f);  // 255·f255 rounds to 1
  EXPECT_EQ(u.lights[0].color_and_intensity.w, 1.0f);
  EXPECT_EQ(u.cell_ambient.w, 1.0f);  // one active light
  EXPECT_EQ(u.light_count, 1);
  EXPECT_EQ(u.layout, 1);
  EXPECT_EQ(u.ndotl_floor, 0.0f);
  EXPECT_EQ(u.ceiling, 1.0f);
  EXPECT_EQ(u.fog_params, (Std140Vec4{10.0f, 400.0f, 1.0f, 0.0f}));
  // float(23·f255) = 0.0901960... and float(40·f255).
  EXPECT_EQ(u.fog_color.x, static_cast<float>(23.0 * static_cast<double>(kByteToFloat)));
  EXPECT_EQ(u.fog_color.z, static_cast<float>(40.0 * static_cast<double>(kByteToFloat)));
  // Nothing but the sun is active.
  for (int i = 1; i < kMaxLights; ++i) EXPECT_EQ(u.lights[i], SceneLight{});
  // The enable is FOGENABLE (fog_on): on with the held range when the keyframes define no fog,
  // off when the player's option (or no tick yet) leaves it off.
  AtmosphereSnapshot held = snap;
  held.fog.enabled = false;
  EXPECT_EQ(SceneLightingUbo::build(held, model).fog_params,
            (Std140Vec4{10.0f, 400.0f, 1.0f, 0.0f}));
  held.fog.enabled = true;
  held.fog_on = false;
  EXPECT_EQ(SceneLightingUbo::build(held, model).fog_params,
            (Std140Vec4{10.0f, 400.0f, 0.0f, 0.0f}));
  // The same as make_frame_lighting's constants.
  const FrameLighting f = make_frame_lighting(snap.lighting(), model);
  EXPECT_EQ(u.cell_ambient.x, f.ambient_rgb.x);
  EXPECT_EQ(u.cell_ambient.y, f.ambient_rgb.y);
  EXPECT_EQ(u.cell_ambient.z, f.ambient_rgb.z);
}

TEST(SceneLightingUboTests, LayoutACarriesBrightnessSeparately) {
  const AtmosphereSnapshot snap = noonish(0.4f);
  const LightingModel legacy = LightingModel::preset(LightingModelKind::kLegacyTerrain);
  const SceneLightingUbo a = SceneLightingUbo::build(snap, legacy, UboLayout::kA);
  EXPECT_EQ(a.layout, 0);
  // Unmultiplied colour /255 and the brightness 0.4 in .w; the count in its own field.
  EXPECT_EQ(a.cell_ambient.x, static_cast<float>(200.0 * static_cast<double>(kByteToFloat)));
  EXPECT_EQ(a.cell_ambient.z, 1.0f);
  EXPECT_EQ(a.cell_ambient.w, 0.4f);
  EXPECT_EQ(a.light_count, 1);
  // The legacy clients' cell ambient is colour·brightness in float: the shader's xyz·w gives
  // Layout B's value exactly.
  const SceneLightingUbo b = SceneLightingUbo::build(snap, legacy, UboLayout::kB);
  for (int c = 0; c < 3; ++c)
    EXPECT_EQ(a.cell_ambient[c] * a.cell_ambient.w, b.cell_ambient[c]) << c;
  // Retail objects quantise after multiplying: Layout A carries the product, brightness 1.
  const LightingModel obj = LightingModel::preset(LightingModelKind::kRetailObject);
  const SceneLightingUbo ao = SceneLightingUbo::build(snap, obj, UboLayout::kA);
  const SceneLightingUbo bo = SceneLightingUbo::build(snap, obj, UboLayout::kB);
  EXPECT_EQ(ao.cell_ambient.w, 1.0f);
  for (int c = 0; c < 3; ++c) EXPECT_EQ(ao.cell_ambient[c], bo.cell_ambient[c]);
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
