// Presets and make_frame_lighting, pinned with numbers worked out independently in python from the
// documented behaviour (SkyDesc::GetLighting, LScape::set_landscape_lighting,
// CellManager::ChangePosition, CLandBlockStruct::calc_lighting,
// PrimD3DRender::UpdateLightsInternal, SmartBox::SetWorldAmbientLight, docs/sky.md "Day groups,
// brackets, lerps", "SkyClock"; docs/lighting.md "retail-terrain", "retail-object", "How the older
// formulas differ from retail"; docs/interior.md "Ambient: SetWorldAmbientLight and the red-only
// switch"). Float32 rounding in python: f32(x) = struct.unpack('<f', struct.pack('<f', x))[0]; each
// float operation is the double operation rounded with f32 (exact: double has >= 2·24 + 2 bits).
// f255 = f32(1/255); b2f(b) = f32(b·f255); light_vertex order: d = max(f32(x·sx) + f32(f32(y·sy) +
// f32(z·sz)), floor), c = f32(f32(sun_rgb·d) + ambient). Bytes: floor(c·255) of the exact product.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>

#include "aclight/lighting.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

float from_bits(std::uint32_t b) {
  return std::bit_cast<float>(b);
}
std::uint32_t bits_of(float f) {
  return std::bit_cast<std::uint32_t>(f);
}

#define EXPECT_BITS(value, expected_bits) EXPECT_EQ(bits_of(value), expected_bits##u) << (value)

// Dereth DayGroup 0 "Sunny", keyframe begin 0.61 (docs/sky.md "The builtin region"): dir_bright
// 0.80, dir colour 250,215,151, amb_bright 0.35, amb colour 230,230,255, heading 90°, pitch 90°.
// With the ratio 0 (at the key) SkyDesc::GetLighting (docs/sky.md "Day groups, brackets, lerps")
// gives, in python:
//   p = f32(90·0.0174532925199433); h = 90·0.0174532925199433
//   S = (f32(sin h·0.8f·cos p), f32(cos h·0.8f·cos p), f32(0.8f·sin p))
//     = (0xb31630f2 ≈ -3.50e-8, 0x19817b7e ≈ 1.34e-23, 0x3f4ccccd = 0.8f)
LightingState sunny_noon() {
  LightingState s;
  s.ambient_level = 0.35f;
  s.ambient_color = Color8{230, 230, 255, 255};
  s.sun = Vec3{from_bits(0xb31630f2u), from_bits(0x19817b7eu), from_bits(0x3f4ccccdu)};
  s.sun_color = Color8{250, 215, 151, 255};
  return s;
}

const LightingModel kTerrain = LightingModel::preset(LightingModelKind::kRetailTerrain);
const LightingModel kObject = LightingModel::preset(LightingModelKind::kRetailObject);

TEST(LightingModel, NamesRoundTrip) {
  const auto names = lighting_model_names();
  ASSERT_EQ(names.size(), 6u);
  EXPECT_EQ(names[0], "retail-terrain");
  EXPECT_EQ(names[5], "legacy-sky");
  for (auto n : names) {
    auto m = LightingModel::from_name(n);
    ASSERT_TRUE(m.has_value()) << n;
    EXPECT_EQ(m->name(), n);
  }
  EXPECT_FALSE(LightingModel::from_name("retail").has_value());
  EXPECT_FALSE(LightingModel::from_name("").has_value());
  EXPECT_EQ(LightingModel::preset(LightingModelKind::kSeed).ndotl_floor, 0.08f);
  EXPECT_EQ(LightingModel::preset(LightingModelKind::kLegacyTerrain).ndotl_floor, 0.08f);
  EXPECT_TRUE(kObject.red_only_ambient);
  EXPECT_FALSE(kObject.enclosed_cell);
}

// Retail terrain (CLandBlockStruct::calc_lighting, docs/lighting.md "retail-terrain"): S as is,
// sun_rgb = b2f(C), ambient = L·A/255, no floor, clamp 1. python: sun_rgb = (0.98039222,
// 0.84313732, 0.59215689); ambient = (f32(0.35f·(230·f255)), f32(b2f(230)·0.35f),
// f32(b2f(255)·0.35f)) = (0.31568629, 0.31568629, 0.34999999).
TEST(RetailTerrain, SunnyNoonFrameConstants) {
  const FrameLighting f = make_frame_lighting(sunny_noon(), kTerrain);
  EXPECT_EQ(f.sun, sunny_noon().sun);
  EXPECT_FLOAT_EQ(f.sun_rgb.x, 0.9803922176361084f);
  EXPECT_FLOAT_EQ(f.sun_rgb.y, 0.8431373238563538f);
  EXPECT_FLOAT_EQ(f.sun_rgb.z, 0.5921568870544434f);
  EXPECT_FLOAT_EQ(f.ambient_rgb.x, 0.31568628549575806f);
  EXPECT_FLOAT_EQ(f.ambient_rgb.y, 0.31568628549575806f);
  EXPECT_FLOAT_EQ(f.ambient_rgb.z, 0.3499999940395355f);
  EXPECT_EQ(f.ndotl_floor, 0.0f);
  EXPECT_EQ(f.ceiling, 1.0f);
}

// A flat vertex under the noon sun: N·S = 0.8, so min(1, C/255·0.8 + 0.35·A/255)
// = (min(1, 1.0996), 0.99019608, 0.82372549). Float path: (1.0, 0x3f7d7d7f, 0x3f52dfad);
// bytes trunc(·255) = (255, 252, 210).
TEST(RetailTerrain, SunnyNoonFlatVertex) {
  const FrameLighting f = make_frame_lighting(sunny_noon(), kTerrain);
  const Rgb c = light_vertex(f, Vec3{0.0f, 0.0f, 1.0f});
  EXPECT_BITS(c.r, 0x3f800000);
  EXPECT_BITS(c.g, 0x3f7d7d7f);
  EXPECT_BITS(c.b, 0x3f52dfad);
  EXPECT_EQ(to_rgba8(c), (Rgba8{255, 252, 210, 255}));
}

// Tilted N = (0.6f, 0, 0.8f): N·S = 0.64 → (0.94313725, 0.85529411, 0.72898039); float bits
// (0x3f717173, 0x3f5af490, 0x3f3a9e76); bytes (240, 218, 185).
TEST(RetailTerrain, SunnyNoonTiltedVertex) {
  const FrameLighting f = make_frame_lighting(sunny_noon(), kTerrain);
  const Rgb c = light_vertex(f, Vec3{0.6f, 0.0f, 0.8f});
  EXPECT_BITS(c.r, 0x3f717173);
  EXPECT_BITS(c.g, 0x3f5af490);
  EXPECT_BITS(c.b, 0x3f3a9e76);
  EXPECT_EQ(to_rgba8(c), (Rgba8{240, 218, 185, 255}));
}

// Facing away (N·S = -0.64 < 0 → 0, no 0.08 floor, CLandBlockStruct::calc_lighting,
// docs/lighting.md "How the older formulas differ from retail"): ambient only, L·A/255 =
// (0.31568629, 0.31568629, 0.35) → bytes (80, 80, 89).
TEST(RetailTerrain, BackFacingGetsAmbientOnly) {
  const FrameLighting f = make_frame_lighting(sunny_noon(), kTerrain);
  const Rgb c = light_vertex(f, Vec3{0.0f, 0.6f, -0.8f});
  EXPECT_BITS(c.r, 0x3ea1a1a2);
  EXPECT_BITS(c.g, 0x3ea1a1a2);
  EXPECT_BITS(c.b, 0x3eb33333);
  EXPECT_EQ(to_rgba8(c), (Rgba8{80, 80, 89, 255}));
}

// Retail object (LScape::set_landscape_lighting, PrimD3DRender::UpdateLightsInternal,
// SmartBox::SetWorldAmbientLight, docs/sky.md "SkyClock"; docs/lighting.md "retail-object";
// docs/interior.md "Ambient: SetWorldAmbientLight and the red-only switch"), outdoors under the
// same noon state:
//   I = f32(sqrt(Sz²+Sy²+Sx²)·0.2 + 0.35f) = 0.51 (0x3f028f5c)
//   red-only: (f32(b2f(230)·I), b2f(230), b2f(255)) = (0.46000004, 0.90196085, 1.0)
//             → q (round half up) = (117, 230, 255)
//   all channels: (0.46000004, 0.46000004, 0.51) → q = (117, 117, 130)
//   sun: m = 0.8 (|S|), Ŝ = (f32(Sx/m), f32(Sy/m), 1.0), sun_rgb = f32(b2f(C)·m)
//        = (0x3f48c8ca, 0x3f2cacae, 0x3ef28c27) = (0.78431380, 0.67450988, 0.47372553).
TEST(RetailObject, RedOnlyAmbientByDefault) {
  const FrameLighting f = make_frame_lighting(sunny_noon(), kObject);
  EXPECT_EQ(f.ambient_rgb, (Vec3{117 * kByteToFloat, 230 * kByteToFloat, 1.0f}));
  EXPECT_BITS(f.sun_rgb.x, 0x3f48c8ca);
  EXPECT_BITS(f.sun_rgb.y, 0x3f2cacae);
  EXPECT_BITS(f.sun_rgb.z, 0x3ef28c27);
  EXPECT_EQ(f.sun.z, 1.0f);
  EXPECT_FLOAT_EQ(f.sun.x, -4.371138828673793e-08f);
  // Facing away from the sun: the quantised ambient itself, (117, 230, 255).
  EXPECT_EQ(to_rgba8(light_vertex(f, Vec3{0.0f, 0.0f, -1.0f})), (Rgba8{117, 230, 255, 255}));
  // Facing it: 117/255 + 0.784 > 1 and the rest clamp too.
  EXPECT_EQ(to_rgba8(light_vertex(f, Vec3{0.0f, 0.0f, 1.0f})), (Rgba8{255, 255, 255, 255}));
}

TEST(RetailObject, AllChannelSwitch) {
  LightingModel m = kObject;
  m.red_only_ambient = false;
  const FrameLighting f = make_frame_lighting(sunny_noon(), m);
  EXPECT_EQ(f.ambient_rgb, (Vec3{117 * kByteToFloat, 117 * kByteToFloat, 130 * kByteToFloat}));
  // python: away (117, 117, 130); up (255, 255, 250) [b: 130/255 + 0.4737 = 0.98353]; tilted
  // N = (0.6, 0, 0.8), N·Ŝ = 0.8: (255, 254, 226).
  EXPECT_EQ(to_rgba8(light_vertex(f, Vec3{0.0f, 0.0f, -1.0f})), (Rgba8{117, 117, 130, 255}));
  EXPECT_EQ(to_rgba8(light_vertex(f, Vec3{0.0f, 0.0f, 1.0f})), (Rgba8{255, 255, 250, 255}));
  const Rgb t = light_vertex(f, Vec3{0.6f, 0.0f, 0.8f});
  EXPECT_BITS(t.g, 0x3f7f9935);
  EXPECT_BITS(t.b, 0x3f638760);
  EXPECT_EQ(to_rgba8(t), (Rgba8{255, 254, 226, 255}));
}

// Enclosed cell (CellManager::ChangePosition, docs/sky.md "SkyClock"): SetWorldAmbientLight(0.2f,
// 0xFFFFFFFF) whatever the state. red: q(f32(1.0·0.2f)) = trunc(0.2f·255 + 0.5) = trunc(51.0000008
// + 0.5) = 51; green and blue stay 1.0 under the red-only rule → 255. With the switch: (51, 51,
// 51).
TEST(RetailObject, EnclosedCellWhiteAmbient) {
  LightingModel m = kObject;
  m.enclosed_cell = true;
  LightingState s = sunny_noon();
  s.ambient_color = Color8{10, 20, 30, 255};  // ignored indoors
  s.ambient_level = 0.9f;
  FrameLighting f = make_frame_lighting(s, m);
  EXPECT_EQ(f.ambient_rgb, (Vec3{51 * kByteToFloat, 1.0f, 1.0f}));
  m.red_only_ambient = false;
  f = make_frame_lighting(s, m);
  EXPECT_EQ(f.ambient_rgb, (Vec3{51 * kByteToFloat, 51 * kByteToFloat, 51 * kByteToFloat}));
  EXPECT_EQ(to_rgba8(light_vertex(f, Vec3{0.0f, 0.0f, -1.0f})), (Rgba8{51, 51, 51, 255}));
}

// q(v) (PrimD3DRender::UpdateLightsInternal, docs/lighting.md "retail-object"): 255 if v >= 1,
// trunc(v·255 + 0.5) if 0 < v < 1, else 0. With a white ambient colour and a sun of no length, I =
// f32(0·0.2 + L) = L and the red ambient is q(L): q(0.5) = trunc(127.5 + 0.5) = 128 (truncation
// would give 127); q(prev(0.5)) = 127; q(0.1f) = trunc(25.50000038 + 0.5) = 26 (truncation 25);
// q(0.9999f) = trunc(254.97 + 0.5) = 255; q(1) = q(1.5) = 255; q(0) = q(-0.1) = 0. And L = 0.3f
// with |S| = 1: I = f32(0.2 + 0.30000001) = 0.5 → 128.
TEST(RetailObject, AmbientQuantisationRoundsHalfUp) {
  auto red_byte = [](float level, Vec3 sun) {
    LightingState s;
    s.ambient_level = level;
    s.ambient_color = Color8{255, 255, 255, 255};
    s.sun = sun;
    const FrameLighting f = make_frame_lighting(s, kObject);
    return static_cast<int>(std::lround(f.ambient_rgb.x * 255.0f));
  };
  const Vec3 none{};
  EXPECT_EQ(red_byte(0.5f, none), 128);
  EXPECT_EQ(red_byte(std::nextafter(0.5f, 0.0f), none), 127);
  EXPECT_EQ(red_byte(0.1f, none), 26);
  EXPECT_EQ(red_byte(0.9999f, none), 255);
  EXPECT_EQ(red_byte(1.0f, none), 255);
  EXPECT_EQ(red_byte(1.5f, none), 255);
  EXPECT_EQ(red_byte(0.0f, none), 0);
  EXPECT_EQ(red_byte(-0.1f, none), 0);
  EXPECT_EQ(red_byte(0.3f, Vec3{0.0f, 0.0f, 1.0f}), 128);
}

// A sun shorter than F_EPSILON on every axis builds no D3D sun
// (PrimD3DRender::UpdateLightsInternal, docs/lighting.md "retail-object"): no diffuse.
TEST(RetailObject, NoSunBelowEpsilon) {
  LightingState s = sunny_noon();
  s.sun = Vec3{0.0001f, -0.0001f, 0.00019f};
  const FrameLighting f = make_frame_lighting(s, kObject);
  EXPECT_EQ(f.sun_rgb, Vec3{});
  EXPECT_EQ(f.sun, Vec3{});
}

// Seed (the design note): level = f32(0.35f + |S|·0.2f) = 0.51; ambient = b2f(A)·0.51 =
// (0.46000004, 0.46000004, 0.51); per vertex min(C/255·max(N·S, 0.08) + ambient, 1).
// Facing away, N·S = -0.8 → floor 0.08: (0x3f09d6a4, 0x3f070708, 0x3f0eaff8)
// ≈ (0.53843141, 0.52745104, 0.55737257) → bytes (137, 134, 142). Retail terrain there: ambient
// only, (80, 80, 89).
TEST(Seed, FloorAndSunAmbientTerm) {
  const LightingModel m = LightingModel::preset(LightingModelKind::kSeed);
  const FrameLighting f = make_frame_lighting(sunny_noon(), m);
  EXPECT_EQ(f.ndotl_floor, 0.08f);
  EXPECT_EQ(f.sun, sunny_noon().sun);
  const Rgb c = light_vertex(f, Vec3{0.0f, 0.0f, -1.0f});
  EXPECT_BITS(c.r, 0x3f09d6a4);
  EXPECT_BITS(c.g, 0x3f070708);
  EXPECT_BITS(c.b, 0x3f0eaff8);
  EXPECT_EQ(to_rgba8(c), (Rgba8{137, 134, 142, 255}));
  // Up: (255, 255, 250) (b = 0.51 + 0.592·0.8 = 0.98373).
  EXPECT_EQ(to_rgba8(light_vertex(f, Vec3{0.0f, 0.0f, 1.0f})), (Rgba8{255, 255, 250, 255}));
  // The parameters are live: floor 0 and scale 0 give the retail terrain formula's bytes.
  LightingModel bare = m;
  bare.ndotl_floor = 0.0f;
  bare.sun_ambient_scale = 0.0f;
  EXPECT_EQ(to_rgba8(light_vertex(make_frame_lighting(sunny_noon(), bare), Vec3{0, 0, -1})),
            (Rgba8{80, 80, 89, 255}));
}

// legacy-terrain: S = (0.3f, 0, 0.4f), |S| = 0.50000001 → Ŝ = (0.6f, 0, 0.8f), dir_bright
// = f32(|S|) = 0.5, sun_color = f32(b2f(C)·0.5) = (0.49019611, 0.42156866, 0.29607844),
// cell_ambient = b2f(A)·0.35f = (0.31568629, 0.31568629, 0.35). python:
//   N = (0, 0, 1):     (0x3f353536, 0x3f272728, 0x3f163ca3) → (180, 166, 149), = retail terrain
//   N = (-0.6, 0, 0.8): (0x3ee7e7e9, 0x3ede1146, 0x3edda554) → (115, 110, 110), = retail terrain
//   N = (0, 0, -1):    floor 0.08 → (0x3eb5b5b6, 0x3eb2e61a, 0x3ebf53ce) → (90, 89, 95);
//                      retail terrain gives ambient only (80, 80, 89).
TEST(LegacyTerrain, NormalisedSunTimesBrightness) {
  LightingState s = sunny_noon();
  s.sun = Vec3{0.3f, 0.0f, 0.4f};
  const LightingModel m = LightingModel::preset(LightingModelKind::kLegacyTerrain);
  const FrameLighting f = make_frame_lighting(s, m);
  EXPECT_EQ(f.sun, (Vec3{0.6f, 0.0f, 0.8f}));
  EXPECT_EQ(f.ndotl_floor, 0.08f);
  EXPECT_EQ(f.ceiling, std::numeric_limits<float>::infinity());
  const Rgb up = light_vertex(f, Vec3{0.0f, 0.0f, 1.0f});
  EXPECT_BITS(up.r, 0x3f353536);
  EXPECT_BITS(up.g, 0x3f272728);
  EXPECT_BITS(up.b, 0x3f163ca3);
  const FrameLighting rt = make_frame_lighting(s, kTerrain);
  EXPECT_EQ(to_rgba8(up), to_rgba8(light_vertex(rt, Vec3{0.0f, 0.0f, 1.0f})));
  const Rgb side = light_vertex(f, Vec3{-0.6f, 0.0f, 0.8f});
  EXPECT_BITS(side.r, 0x3ee7e7e9);
  EXPECT_BITS(side.g, 0x3ede1146);
  EXPECT_BITS(side.b, 0x3edda554);
  const Rgb down = light_vertex(f, Vec3{0.0f, 0.0f, -1.0f});
  EXPECT_BITS(down.r, 0x3eb5b5b6);
  EXPECT_BITS(down.g, 0x3eb2e61a);
  EXPECT_BITS(down.b, 0x3ebf53ce);
  EXPECT_EQ(to_rgba8(down), (Rgba8{90, 89, 95, 255}));
  EXPECT_EQ(to_rgba8(light_vertex(rt, Vec3{0.0f, 0.0f, -1.0f})), (Rgba8{80, 80, 89, 255}));
}

// No clamp: S = (0, 0, 1.5f), N up → b2f(C)·1.5 + ambient = (0x3fe4a4a6, 0x3fca4a4c, 0x3f9e7e7f)
// ≈ (1.786, 1.580, 1.238); the bytes saturate at 255.
TEST(LegacyTerrain, DoesNotClamp) {
  LightingState s = sunny_noon();
  s.sun = Vec3{0.0f, 0.0f, 1.5f};
  const FrameLighting f =
      make_frame_lighting(s, LightingModel::preset(LightingModelKind::kLegacyTerrain));
  const Rgb c = light_vertex(f, Vec3{0.0f, 0.0f, 1.0f});
  EXPECT_BITS(c.r, 0x3fe4a4a6);
  EXPECT_BITS(c.g, 0x3fca4a4c);
  EXPECT_BITS(c.b, 0x3f9e7e7f);
  EXPECT_EQ(to_rgba8(c), (Rgba8{255, 255, 255, 255}));
}

// "Baked once": the ambient frozen at load time (here midnight-ish) stays whatever the state.
TEST(LegacyTerrain, BakedCellAmbientIgnoresLaterStates) {
  LightingState at_load = sunny_noon();
  at_load.ambient_level = 0.5f;
  at_load.ambient_color = Color8{200, 100, 255, 255};
  const LightingModel m =
      LightingModel::preset(LightingModelKind::kLegacyTerrain).bake_cell_ambient(at_load);
  ASSERT_TRUE(m.baked_cell_ambient.has_value());
  // b2f(200)·0.5 = 0.39215687, b2f(100)·0.5 = 0.19607843, 1.0·0.5 = 0.5.
  const FrameLighting f = make_frame_lighting(sunny_noon(), m);
  EXPECT_FLOAT_EQ(f.ambient_rgb.x, 0.39215687f);
  EXPECT_FLOAT_EQ(f.ambient_rgb.y, 0.19607843f);
  EXPECT_EQ(f.ambient_rgb.z, 0.5f);
  const FrameLighting live =
      make_frame_lighting(sunny_noon(), LightingModel::preset(LightingModelKind::kLegacyTerrain));
  EXPECT_FLOAT_EQ(live.ambient_rgb.x, 0.31568629f);
}

// legacy-mesh: same constants as legacy-terrain but max(0, ·) and per pixel.
TEST(LegacyMesh, NoFloorPerPixel) {
  LightingState s = sunny_noon();
  s.sun = Vec3{0.3f, 0.0f, 0.4f};
  const FrameLighting f =
      make_frame_lighting(s, LightingModel::preset(LightingModelKind::kLegacyMesh));
  EXPECT_TRUE(f.per_pixel);
  EXPECT_EQ(f.ndotl_floor, 0.0f);
  EXPECT_EQ(to_rgba8(light_vertex(f, Vec3{0.0f, 0.0f, -1.0f})), (Rgba8{80, 80, 89, 255}));
  EXPECT_EQ(to_rgba8(light_vertex(f, Vec3{0.0f, 0.0f, 1.0f})), (Rgba8{180, 166, 149, 255}));
}

// legacy-sky: sun_dir = −Ŝ (the direction the light travels), so a dome's inward normal at the
// sun, −Ŝ, gets the full sun: emissive 0.1 + ambient + sun_color·1 = (0x3f67e7e8, 0x3f565657,
// 0x3f3efeff) ≈ (0.90588236, 0.83725494, 0.74607843).
TEST(LegacySky, EmissiveAmbientAndSun) {
  LightingState s = sunny_noon();
  s.sun = Vec3{0.3f, 0.0f, 0.4f};
  LightingModel m = LightingModel::preset(LightingModelKind::kLegacySky);
  m.emissive = Vec3{0.1f, 0.1f, 0.1f};
  const FrameLighting f = make_frame_lighting(s, m);
  EXPECT_EQ(f.sun, (Vec3{-0.6f, -0.0f, -0.8f}));
  const Rgb c = light_vertex(f, Vec3{-0.6f, 0.0f, -0.8f});
  EXPECT_BITS(c.r, 0x3f67e7e8);
  EXPECT_BITS(c.g, 0x3f565657);
  EXPECT_BITS(c.b, 0x3f3efeff);
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
