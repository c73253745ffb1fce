// make_frame_lighting: every model's per-frame constants, computed once per relight (issue 2;
// LScape::set_landscape_lighting, CellManager::ChangePosition, CLandBlockStruct::calc_lighting,
// PrimD3DRender::UpdateLightsInternal, SmartBox::SetWorldAmbientLight (docs/sky.md "SkyClock";
// docs/lighting.md "retail-terrain", "retail-object"; docs/interior.md "Ambient:
// SetWorldAmbientLight and the red-only switch"). Each model is reduced to the one per-vertex form
// of light_vertex: d = max(N·sun, floor); rgb = min(sun_rgb·d + ambient_rgb, ceiling). The mapping
// of each model, and where it rounds, is in docs/lighting.md "Presets".
#include <cmath>
#include <limits>

#include "aclight/lighting.hpp"
#include "lighting/lighting_detail.hpp"

namespace aclight {

namespace {

using detail::byte_to_float;
using detail::scale_color;
using lighting_detail::quantise_ambient;

// F_EPSILON, float 0.0002 (docs/lighting.md "Float versus x87 double")
constexpr float kEpsilon = 0.00019999999f;
constexpr float kInf = std::numeric_limits<float>::infinity();

double d(float v) {
  return static_cast<double>(v);
}

// |S| with the sum in the order z, y, x (LScape::set_landscape_lighting,
// CellManager::ChangePosition's calc_object_light, docs/sky.md "SkyClock").
double length_zyx(Vec3 s) {
  return std::sqrt(d(s.z) * d(s.z) + d(s.y) * d(s.y) + d(s.x) * d(s.x));
}
// |S| with the sum in the order y, z, x (PrimD3DRender::UpdateLightsInternal, docs/lighting.md
// "retail-object", the D3D sun diffuse).
double length_yzx(Vec3 s) {
  return std::sqrt(d(s.y) * d(s.y) + d(s.z) * d(s.z) + d(s.x) * d(s.x));
}
// |S| as a port computes it (x, y, z).
double length_xyz(Vec3 s) {
  return std::sqrt(d(s.x) * d(s.x) + d(s.y) * d(s.y) + d(s.z) * d(s.z));
}

// S / |S| rounded to float per component, or 0 when |S| is below F_EPSILON (a sun of no length
// lights nothing; avoids 0/0).
Vec3 normalised(Vec3 s, double len) {
  if (!(len >= kEpsilon)) return Vec3{};
  return Vec3{static_cast<float>(d(s.x) / len), static_cast<float>(d(s.y) / len),
              static_cast<float>(d(s.z) / len)};
}

// CLandBlockStruct::calc_lighting (docs/lighting.md "retail-terrain"): ar = A.R·f255 kept in
// double, ag, ab rounded to float; AR = L·ar, AG = ag·L, AB = ab·L in double. light_vertex adds in
// float, so each term is rounded to float here (the one deliberate departure from retail's x87
// evaluation; measured in docs/lighting.md).
FrameLighting retail_terrain(const LightingState& s) {
  FrameLighting f;
  f.sun = s.sun;
  f.sun_rgb = Vec3{byte_to_float(s.sun_color.r), byte_to_float(s.sun_color.g),
                   byte_to_float(s.sun_color.b)};
  const double l = d(s.ambient_level);
  const double ar = d(s.ambient_color.r) * d(kByteToFloat);  // exact, kept in double
  f.ambient_rgb =
      Vec3{static_cast<float>(l * ar), static_cast<float>(d(byte_to_float(s.ambient_color.g)) * l),
           static_cast<float>(d(byte_to_float(s.ambient_color.b)) * l)};
  // "If dot < 0, dot = 0" (CLandBlockStruct::calc_lighting, docs/lighting.md "retail-terrain"): no
  // 0.08 floor
  f.ndotl_floor = 0.0f;
  f.ceiling = 1.0f;      // clamp per channel at most 1.0 (step 4.4)
  return f;
}

// The D3D fixed-function path for an ordinary object (RenderDeviceD3D::SetCurrentMaterial,
// docs/interior.md "Hardware lights and materials"): Md = Ma = 1, rgb = clamp01(Me + Ambient_rs +
// (C/255)·|S|·max(0, N̂·Ŝ)).
FrameLighting retail_object(const LightingState& s, const LightingModel& m) {
  FrameLighting f;
  // Ambient intensity and colour: SetWorldAmbientLight(I, colour) (LScape::set_landscape_lighting,
  // CellManager::ChangePosition, docs/sky.md "SkyClock").
  float intensity;
  Color8 colour;
  if (m.enclosed_cell) {
    // CellManager::ChangePosition (docs/sky.md "SkyClock"): fixed 0.2f
    intensity = 0.2f;
    colour = Color8{255, 255, 255, 255};  // 0xFFFFFFFF
  } else {
    // float( sqrt(Sz² + Sy² + Sx²)·0.2 + ambient_level ), in double; 0.2 taken as a double literal
    // (LScape::set_landscape_lighting, docs/sky.md "SkyClock"; [uncertain], ≤ 1 ulp of the float,
    // invisible after q).
    intensity = static_cast<float>(length_zyx(s.sun) * 0.2 + d(s.ambient_level));
    colour = s.ambient_color;
  }
  // SmartBox::SetWorldAmbientLight (docs/interior.md "Ambient: SetWorldAmbientLight and the
  // red-only switch"): rgb = SetColor32(colour); rgb.r ×= I (only red, [uncertain]; the switch
  // scales all three). Each product formed in double and stored to float.
  float amb[3] = {byte_to_float(colour.r), byte_to_float(colour.g), byte_to_float(colour.b)};
  for (int c = 0; c < 3; ++c) {
    if (c == 0 || !m.red_only_ambient) amb[c] = static_cast<float>(d(amb[c]) * d(intensity));
  }
  // PrimD3DRender::UpdateLightsInternal (docs/lighting.md "retail-object"): ambientBoostFactor 1.0,
  // q(v) per channel, D3DRS_AMBIENT bytes. The device turns the bytes back into floats; we use the
  // client's own byte→float (f255), for which the round trip is lossless (RGBColor::SetColor32,
  // docs/sky.md "Pre-multiplied colours").
  f.ambient_rgb = Vec3{byte_to_float(quantise_ambient(amb[0])) + m.emissive.x,
                       byte_to_float(quantise_ambient(amb[1])) + m.emissive.y,
                       byte_to_float(quantise_ambient(amb[2])) + m.emissive.z};
  // PrimD3DRender::UpdateLightsInternal (docs/lighting.md "retail-object"): the sun is (re)built
  // only when some |S_i| >= 0.0002; Diffuse = float(sunlight_color × m) with m = sqrt(Sy² + Sz² +
  // Sx²); D3D normalises the direction. Without a valid sun retail keeps the previous one; we have
  // no history and light nothing.
  const Vec3 sv = s.sun;
  if (std::fabs(sv.x) >= kEpsilon || std::fabs(sv.y) >= kEpsilon || std::fabs(sv.z) >= kEpsilon) {
    const double len = length_yzx(sv);
    f.sun = normalised(sv, len);
    f.sun_rgb = Vec3{static_cast<float>(d(byte_to_float(s.sun_color.r)) * len),
                     static_cast<float>(d(byte_to_float(s.sun_color.g)) * len),
                     static_cast<float>(d(byte_to_float(s.sun_color.b)) * len)};
  }
  f.ndotl_floor = 0.0f;  // D3D's max(0, N̂·L̂)
  f.ceiling = 1.0f;      // clamp01
  return f;
}

// The seed design note: ambient = (amb_bright + |S|·scale)·amb_color per frame; per vertex
// min(dir_color·max(N·S, floor) + ambient, 1), S not normalised.
FrameLighting seed(const LightingState& s, const LightingModel& m) {
  FrameLighting f;
  f.sun = s.sun;
  f.sun_rgb = Vec3{byte_to_float(s.sun_color.r), byte_to_float(s.sun_color.g),
                   byte_to_float(s.sun_color.b)};
  const float level =
      static_cast<float>(d(s.ambient_level) + length_xyz(s.sun) * d(m.sun_ambient_scale));
  f.ambient_rgb = scale_color(s.ambient_color, level);
  f.ndotl_floor = m.ndotl_floor;
  f.ceiling = 1.0f;
  return f;
}

// The older clients: sun_dir = −Ŝ (the way the light travels), sun_color = dir_color·dir_bright,
// cell_ambient = amb_color·amb_bright; all in float, no clamp (the framebuffer clamps).
FrameLighting legacy(const LightingState& s, const LightingModel& m) {
  FrameLighting f;
  const double len = length_xyz(s.sun);
  const float dir_bright = static_cast<float>(len);
  const Vec3 toward = normalised(s.sun, len);  // −sun_dir
  f.sun_rgb = scale_color(s.sun_color, dir_bright);
  const Rgb amb =
      m.baked_cell_ambient ? *m.baked_cell_ambient : lighting_detail::legacy_cell_ambient(s);
  f.ambient_rgb = Vec3{amb.r, amb.g, amb.b};
  f.ceiling = kInf;
  switch (m.kind) {
    case LightingModelKind::kLegacyTerrain:
      // sun_color·max(dot(N, −sun_dir), 0.08) + cell_ambient
      f.sun = toward;
      f.ndotl_floor = m.ndotl_floor;
      break;
    case LightingModelKind::kLegacyMesh:
      // cell_ambient + sun_color·max(0, dot(N, −forward)), per pixel
      f.sun = toward;
      f.ndotl_floor = 0.0f;
      f.per_pixel = true;
      break;
    default:  // kLegacySky: emissive + ambient + sun_color·max(dot(N, sun_dir), 0)
      f.sun = Vec3{-toward.x, -toward.y, -toward.z};
      f.ndotl_floor = 0.0f;
      f.ambient_rgb = Vec3{m.emissive.x + amb.r, m.emissive.y + amb.g, m.emissive.z + amb.b};
      break;
  }
  return f;
}

}  // namespace

FrameLighting make_frame_lighting(const LightingState& state, const LightingModel& model) {
  switch (model.kind) {
    case LightingModelKind::kRetailTerrain:
      return retail_terrain(state);
    case LightingModelKind::kRetailObject:
      return retail_object(state, model);
    case LightingModelKind::kSeed:
      return seed(state, model);
    case LightingModelKind::kLegacyTerrain:
    case LightingModelKind::kLegacyMesh:
    case LightingModelKind::kLegacySky:
      return legacy(state, model);
  }
  return retail_terrain(state);
}

}  // namespace aclight
