// The sky pass on the GPU (docs/gpu.md "Sky pass"): a sky object on a solid-colour Surface renders
// the colour of the retail-object formula (RenderDeviceD3D::SetCurrentMaterial with
// PrimD3DRender::UpdateLightsInternal and SmartBox::SetWorldAmbientLight, docs/lighting.md
// "retail-object", and the GameSky::UseTime values, docs/gpu.md "Sky pass"), worked out here by
// hand; depth test ALWAYS; the after pass drawn after the terrain.
#include <gtest/gtest.h>

#include "aclight/gl_scene.hpp"
#include "gpu/gl_test_support.hpp"
#include "gpu/scene_test_assets.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

// The frame's lighting: sun S = 0.5·(0, 0.6, −0.8) (toward the light; dir_bright 0.5) with
// colour (200, 180, 160); object ambient intensity 0.5 with colour (40, 60, 80). The square's
// normal is (0, 0, −1), so N̂·L̂ = 0.8.
AtmosphereSnapshot test_snapshot() {
  AtmosphereSnapshot s;
  s.sun = Vec3{0.0f, 0.3f, -0.4f};
  s.dir_bright = 0.5f;
  s.dir_color_raw = Color8{200, 180, 160, 255};
  s.object_ambient_intensity = 0.5f;
  s.object_ambient_color = Color8{40, 60, 80, 255};
  s.fog_on = false;
  return s;
}

// Draws the day group's one sky object (state `sky`) over an empty terrain, looking straight up
// from the origin at the square 500 units above.
Result<RgbaImage> render_sky(GlContext& ctx, const test::SquareSpec& spec, SkyObjectState sky,
                             bool after_pass = false) {
  AtmosphereSnapshot snap = test_snapshot();
  sky.gfx_id = test::kSquareGfxObj;
  if (after_pass) sky.properties |= kSkyAfterPass;
  snap.sky_objects = {sky};
  const TerrainScene scene;  // no terrain: the sky pass alone
  ACLIGHT_TRY_ASSIGN(std::unique_ptr<RetailScene> rs,
                     RetailScene::create(ctx, test::square_assets(spec)));
  TerrainRenderSettings settings;
  settings.width = settings.height = 32;
  settings.camera = Camera::look_at(Vec3{0.0f, 0.0f, 0.0f}, Vec3{0.0f, 0.0f, 100.0f}, 67.5f, 1.0f);
  settings.sky = SkyMode::kRetail;
  settings.model = LightingModel::preset(LightingModelKind::kRetailTerrain);
  ACLIGHT_TRY(rs->update_sky(snap, scene, settings.camera.eye, SkyPassContext{}, 0.0));
  settings.scene = &rs->draw_list();
  return render_terrain(ctx, scene, snap, settings);
}

Rgba8 centre(const RgbaImage& img) {
  const std::size_t i = (static_cast<std::size_t>(img.height / 2) * img.width + img.width / 2) * 4;
  return Rgba8{img.rgba[i], img.rgba[i + 1], img.rgba[i + 2], img.rgba[i + 3]};
}

// The framebuffer holds unorm8: GL converts the float colour to the nearest byte (±1 allowed for
// the conversion's rounding freedom; the float value itself is flat across the square).
void expect_near_bytes(Rgba8 got, double r, double g, double b) {
  EXPECT_NEAR(got.r, r, 1.0);
  EXPECT_NEAR(got.g, g, 1.0);
  EXPECT_NEAR(got.b, b, 1.0);
}

TEST(GlSkyPass, SolidLuminousSurfaceRendersTheRetailObjectFormula) {
  ACLIGHT_REQUIRE_GL(ctx);
  // Surface colour (128, 255, 64), luminosity L = 0.2. The sky keyframe sets nothing (−1s), so
  // the part keeps the default material: Md = Ma = 1, Me = L (RenderMeshSubset).
  test::SquareSpec spec;
  spec.color = 0xFF80FF40u;
  spec.luminosity = 0.2f;
  auto img = render_sky(*ctx, spec, SkyObjectState{});
  ASSERT_TRUE(img.ok()) << img.error().message;
  // D3DRS_AMBIENT (SetWorldAmbientLight, red only): R = q(40/255·0.5) = trunc(20 + 0.5) = 20,
  // G = 60, B = 80. Sun Ld = (200, 180, 160)/255·0.5; Ld·0.8 = (80, 72, 64)/255.
  // lit = clamp01(0.2 + Amb + Ld·0.8) = (51 + 20 + 80, 51 + 60 + 72, 51 + 80 + 64)/255
  //     = (151, 183, 195)/255; × the colour (MODULATE): (151·128, 183·255, 195·64)/255².
  expect_near_bytes(centre(*img), 151.0 * 128 / 255, 183.0, 195.0 * 64 / 255);
}

TEST(GlSkyPass, KeyframeLuminosityAndMaxBrightSetTheMaterial) {
  ACLIGHT_REQUIRE_GL(ctx);
  // A non-luminous white surface; the keyframe gives luminosity 20 and max_bright 50
  // (GameSky::UseTime): Me = 0.2, Md = 0.5, Ma = 1.
  test::SquareSpec spec;
  spec.color = 0xFFFFFFFFu;
  SkyObjectState sky;
  sky.luminosity = 20.0f;
  sky.max_bright = 50.0f;
  auto img = render_sky(*ctx, spec, sky);
  ASSERT_TRUE(img.ok()) << img.error().message;
  // lit = 0.2 + Amb + 0.5·Ld·0.8 = (51 + 20 + 40, 51 + 60 + 36, 51 + 80 + 32)/255.
  expect_near_bytes(centre(*img), 111.0, 147.0, 163.0);
}

TEST(GlSkyPass, TransparentHundredHidesTheObject) {
  ACLIGHT_REQUIRE_GL(ctx);
  test::SquareSpec spec;
  spec.luminosity = 0.2f;
  SkyObjectState sky;
  sky.transparent = 100.0f;
  auto img = render_sky(*ctx, spec, sky);
  ASSERT_TRUE(img.ok()) << img.error().message;
  expect_near_bytes(centre(*img), 0.0, 0.0, 0.0);  // retail's black clear
}

TEST(GlSkyPass, HalfTransparentBlendsOverTheClear) {
  ACLIGHT_REQUIRE_GL(ctx);
  // transparent 50: the surfaces become translucent (t = 0.5, SRCALPHA/INVSRCALPHA) and the
  // material alpha is 1 − 0.5, so over black the colour is halved.
  test::SquareSpec spec;
  spec.color = 0xFFFFFFFFu;
  spec.luminosity = 0.2f;
  SkyObjectState sky;
  sky.transparent = 50.0f;
  auto img = render_sky(*ctx, spec, sky);
  ASSERT_TRUE(img.ok()) << img.error().message;
  expect_near_bytes(centre(*img), 151.0 * 0.5, 183.0 * 0.5, 195.0 * 0.5);
}

TEST(GlSkyPass, AfterPassObjectIsDrawnInTheWeatherPass) {
  ACLIGHT_REQUIRE_GL(ctx);
  test::SquareSpec spec;
  spec.color = 0xFF80FF40u;
  spec.luminosity = 0.2f;
  auto img = render_sky(*ctx, spec, SkyObjectState{}, /*after_pass=*/true);
  ASSERT_TRUE(img.ok()) << img.error().message;
  expect_near_bytes(centre(*img), 151.0 * 128 / 255, 183.0, 195.0 * 64 / 255);
}

TEST(GlSkyPass, FarPlaneIsFourTimesTheCameras) {
  ACLIGHT_REQUIRE_GL(ctx);
  // The camera's far plane is 4000 (Camera::look_at's default, retail's zfar): GameSky::Draw
  // draws out to 16000, so a square 8000 units away is drawn and one 20000 away is clipped.
  test::SquareSpec spec;
  spec.color = 0xFF80FF40u;
  spec.luminosity = 0.2f;
  spec.z = 8000.0f;
  auto near_img = render_sky(*ctx, spec, SkyObjectState{});
  ASSERT_TRUE(near_img.ok()) << near_img.error().message;
  expect_near_bytes(centre(*near_img), 151.0 * 128 / 255, 183.0, 195.0 * 64 / 255);
  spec.z = 20000.0f;
  spec.half = 20000.0f;
  auto far_img = render_sky(*ctx, spec, SkyObjectState{});
  ASSERT_TRUE(far_img.ok()) << far_img.error().message;
  expect_near_bytes(centre(*far_img), 0.0, 0.0, 0.0);
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
