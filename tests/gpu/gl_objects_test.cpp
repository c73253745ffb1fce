// Static objects on the GPU (docs/gpu.md "Objects"): an object's pixels at its vertices match a CPU
// evaluation of the D3D9 fixed-function formula (d3d_light_vertex with the outdoor light set: the
// sun in slot 0, the quantised world ambient; useSunlightSet and
// RenderDeviceD3D::SetCurrentMaterial; docs/interior.md "Light lists and slots", "Hardware lights
// and materials") times the surface colour; the alpha list; back-face culling.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "aclight/gl_object_lighting.hpp"
#include "aclight/gl_renderer.hpp"
#include "gpu/gl_test_support.hpp"
#include "gpu/scene_test_assets.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

AtmosphereSnapshot test_snapshot() {
  AtmosphereSnapshot s;
  s.sun = Vec3{0.25f, -0.35f, 0.55f};  // toward the light, |S| = dir_bright
  s.dir_bright = std::sqrt(0.25f * 0.25f + 0.35f * 0.35f + 0.55f * 0.55f);
  s.dir_color_raw = Color8{250, 215, 151, 255};
  s.object_ambient_intensity = 0.47f;
  s.object_ambient_color = Color8{230, 230, 255, 255};
  return s;
}

// Vertex normals of many directions, not unit length (NORMALIZENORMALS renormalises them),
// some facing away from the sun.
test::GridSpec grid_spec() {
  test::GridSpec g;
  for (int k = 0; k < 25; ++k) {
    const float a = 0.7f * static_cast<float>(k), b = 0.35f + 0.05f * static_cast<float>(k);
    g.normals[k] = Vec3{1.7f * std::sin(a) * std::cos(b), 1.7f * std::cos(a) * std::cos(b),
                        1.7f * std::sin(b)};
  }
  return g;
}

Result<RgbaImage> render_grid(GlContext& ctx, const test::GridSpec& spec,
                              const AtmosphereSnapshot& snap) {
  const auto assets = test::grid_assets(spec);
  ACLIGHT_TRY_ASSIGN(std::unique_ptr<ObjectRenderer> objects, ObjectRenderer::create(ctx));
  ACLIGHT_TRY(objects->load(*assets, test::kGridGfxObj));
  SceneDrawList list;
  list.renderer = objects.get();
  ObjectDraw d;
  d.gfx_id = test::kGridGfxObj;
  list.objects = {d};
  const TerrainScene scene;  // objects only
  TerrainRenderSettings settings;
  settings.width = settings.height = 49;
  // Orthographic, straight down: pixel (x, y) has its centre at (x + 0.5, 48.5 − y).
  settings.camera = Camera::top(0.0f, 49.0f, 0.0f, 49.0f, -10.0f, 10.0f);
  settings.scene = &list;
  return render_terrain(ctx, scene, snap, settings);
}

TEST(GlObjects, VertexPixelsMatchTheD3DFixedFunctionFormula) {
  ACLIGHT_REQUIRE_GL(ctx);
  const test::GridSpec spec = grid_spec();
  const AtmosphereSnapshot snap = test_snapshot();
  auto img = render_grid(*ctx, spec, snap);
  ASSERT_TRUE(img.ok()) << img.error().message;
  // The CPU formula: the outdoor light set, the default material (Md = Ma = 1, Me = 0).
  const HardwareLightingUbo lights = HardwareLightingUbo::build(outdoor_object_lighting(snap));
  int worst = 0, lit_count = 0;
  for (int j = 1; j <= 3; ++j) {
    for (int i = 1; i <= 3; ++i) {  // the interior vertices: every triangle around them drawn
      const int k = 5 * j + i;
      const Vec3 p{spec.x0 + spec.step * i, spec.y0 + spec.step * j, 0.0f};
      const Rgb c = d3d_light_vertex(lights, object_material(), p, spec.normals[k]);
      const int px = static_cast<int>(p.x - 0.5f), py = 48 - static_cast<int>(p.y - 0.5f);
      const std::uint8_t* got = &img->rgba[(static_cast<std::size_t>(py) * 49 + px) * 4];
      const float want[3] = {c.r, c.g, c.b};
      for (int ch = 0; ch < 3; ++ch) {
        const int expect = static_cast<int>(std::lround(want[ch] * 255.0f));
        worst = std::max(worst, std::abs(got[ch] - expect));
        EXPECT_NEAR(got[ch], expect, 1) << "vertex " << k << " channel " << ch;
      }
      if (c.r > 0.5f) ++lit_count;
    }
  }
  // The sun lights some vertices well above the ambient (the test exercises the N·L term).
  EXPECT_GT(lit_count, 0);
  RecordProperty("worst_byte_difference", worst);
  std::printf("worst byte difference at the vertices: %d\n", worst);
}

TEST(GlObjects, LuminousSurfaceAddsItsEmissive) {
  ACLIGHT_REQUIRE_GL(ctx);
  test::GridSpec spec = grid_spec();
  spec.luminosity = 0.125f;
  spec.color = 0xFF808080u;  // grey: MODULATE halves (128/255) the lit colour
  const AtmosphereSnapshot snap = test_snapshot();
  auto img = render_grid(*ctx, spec, snap);
  ASSERT_TRUE(img.ok()) << img.error().message;
  const HardwareLightingUbo lights = HardwareLightingUbo::build(outdoor_object_lighting(snap));
  const Vec3 p{spec.x0 + spec.step * 2, spec.y0 + spec.step * 2, 0.0f};
  const Rgb c = d3d_light_vertex(lights, object_material(0.125f), p, spec.normals[12]);
  const std::uint8_t* got = &img->rgba[(static_cast<std::size_t>(48 - 24) * 49 + 24) * 4];
  EXPECT_NEAR(got[0], std::lround(c.r * 128.0f), 1);
  EXPECT_NEAR(got[1], std::lround(c.g * 128.0f), 1);
  EXPECT_NEAR(got[2], std::lround(c.b * 128.0f), 1);
}

TEST(GlObjects, OutdoorLightSetIsTheSunAndTheQuantisedAmbient) {
  const AtmosphereSnapshot snap = test_snapshot();
  const D3DLightingState st = outdoor_object_lighting(snap);
  // q(230/255·0.47) = trunc(108.1 + 0.5) = 108 (red only); green and blue keep 230, 255.
  EXPECT_EQ(st.ambient.r, 108);
  EXPECT_EQ(st.ambient.g, 230);
  EXPECT_EQ(st.ambient.b, 255);
  ASSERT_TRUE(st.lights[0].has_value());
  EXPECT_EQ(st.lights[0]->type, D3DLightType::kDirectional);
  EXPECT_FLOAT_EQ(st.lights[0]->direction.x, -0.25f);  // the way the light travels: −S
  EXPECT_NEAR(st.lights[0]->diffuse.x, 250.0 / 255.0 * snap.dir_bright, 1e-6);
  for (int k = 1; k < kHardwareLightSlots; ++k) EXPECT_FALSE(st.lights[k].has_value());
}

TEST(GlObjects, BackFacesAreCulled) {
  ACLIGHT_REQUIRE_GL(ctx);
  // The square seen from above while it faces down: culled, the clear stays black.
  test::SquareSpec spec;
  spec.half = 20.0f;
  spec.z = 0.0f;
  spec.luminosity = 1.0f;
  const auto assets = test::square_assets(spec);
  auto objects = ObjectRenderer::create(*ctx);
  ASSERT_TRUE(objects.ok());
  ASSERT_TRUE((*objects)->load(*assets, test::kSquareGfxObj).ok());
  SceneDrawList list;
  list.renderer = objects->get();
  ObjectDraw d;
  d.gfx_id = test::kSquareGfxObj;
  list.objects = {d};
  TerrainRenderSettings settings;
  settings.width = settings.height = 16;
  settings.camera = Camera::top(-8.0f, 8.0f, -8.0f, 8.0f, -10.0f, 10.0f);
  settings.scene = &list;
  auto img = render_terrain(*ctx, TerrainScene{}, test_snapshot(), settings);
  ASSERT_TRUE(img.ok()) << img.error().message;
  EXPECT_EQ(img->rgba[8 * 16 * 4 + 8 * 4], 0);
  // Turned to face up, it is drawn (luminosity 1 saturates: white × the colour).
  spec.facing_down = false;
  const auto up = test::square_assets(spec);
  auto objects2 = ObjectRenderer::create(*ctx);
  ASSERT_TRUE(objects2.ok());
  ASSERT_TRUE((*objects2)->load(*up, test::kSquareGfxObj).ok());
  list.renderer = objects2->get();
  auto img2 = render_terrain(*ctx, TerrainScene{}, test_snapshot(), settings);
  ASSERT_TRUE(img2.ok()) << img2.error().message;
  EXPECT_EQ(img2->rgba[8 * 16 * 4 + 8 * 4 + 1], 255);  // green of 0xFF80FF40
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
