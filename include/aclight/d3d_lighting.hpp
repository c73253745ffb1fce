// Direct3D 9 fixed-function vertex lighting as retail configures it indoors: the world ambient
// (SmartBox::SetWorldAmbientLight, with the red-only switch), hardware point, spot and
// directional lights built from LIGHTINFO (PrimD3DRender::config_hardware_light), the material
// colour sources (baked env-cell colour as emissive), the std140 block the GLSL reads
// (shaders/d3d_lighting.glsl) and the CPU reference of the per-vertex formula.
// docs/interior.md "Hardware lights".
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

#include "aclight/export.hpp"
#include "aclight/lighting.hpp"
#include "aclight/static_light.hpp"
#include "aclight/ubo.hpp"

namespace aclight {

// ---- Ambient ----

// SmartBox::SetWorldAmbientLight(intensity, colour) followed by the D3DRS_AMBIENT quantisation
// of PrimD3DRender::UpdateLightsInternal: v = float(byte·f255) per channel; red only (the
// decompile's reading, the default) or every channel (`red_only = false`) becomes
// float(v·intensity); then each channel is q(v) = 255 if v ≥ 1, trunc(v·255 + 0.5) if 0 < v < 1,
// else 0. Returns the D3DRS_AMBIENT bytes (alpha 255).
ACLIGHT_API Color8 set_world_ambient_light(float intensity, Color8 color, bool red_only = true);
// CellManager::ChangePosition in an enclosed cell: SetWorldAmbientLight(0.2f, 0xFFFFFFFF):
// (51, 255, 255) red-only, (51, 51, 51) with every channel scaled.
inline constexpr float kEnclosedCellAmbient = 0.2f;
ACLIGHT_API Color8 enclosed_cell_ambient(bool red_only = true);

// ---- Hardware lights ----

// D3DLIGHTTYPE.
enum class D3DLightType : std::int32_t { kPoint = 1, kSpot = 2, kDirectional = 3 };

// One D3DLIGHT9 as the device holds it, in AC axes. (The client swaps y and z for D3D, a
// reflection that changes no distance and no dot product; the lighting is computed here without
// it.) Ambient and specular are 0 for every light retail builds and are not kept.
struct HardwareLight {
  D3DLightType type = D3DLightType::kPoint;
  Vec3 diffuse;    // Ld, may exceed 1
  Vec3 position;   // point, spot
  Vec3 direction;  // directional, spot: D3D's Direction, the way the light travels (normalised
                   // by the device, not here)
  float range = 0.0f;
  float attenuation0 = 0.0f, attenuation1 = 1.0f, attenuation2 = 0.0f;
  float falloff = 1.0f;            // spot falloff between theta and phi
  float theta = 0.0f, phi = 0.0f;  // spot cone angles, radians
  friend bool operator==(const HardwareLight&, const HardwareLight&) = default;
};

// rangeAdjust: the hardware range is falloff × 1.5.
inline constexpr float kHardwareRangeAdjust = 1.5f;

// PrimD3DRender::config_hardware_light (with the colour quantisation of Render::insert_light):
// diffuse = float(float(trunc(color·255) byte · f255) × intensity) per channel (the byte is the
// low 8 bits of the truncated value); point and spot: range = float(falloff × range_adjust),
// attenuation (0, 1, 0) so atten = 1/d, falloff 1; spot: theta = phi = cone_angle; directional
// and spot: direction = the light's heading as given (read literally the opposite sense from the
// bake's, docs/interior.md "Directional").
ACLIGHT_API HardwareLight config_hardware_light(const StaticLight& light,
                                                float range_adjust = kHardwareRangeAdjust);

// ---- What the device lights a draw with ----

inline constexpr int kHardwareLightSlots = 8;

// D3DRS_AMBIENT and the eight light slots (an empty slot is LightEnable(false)).
struct D3DLightingState {
  Color8 ambient{0, 0, 0, 255};
  std::array<std::optional<HardwareLight>, kHardwareLightSlots> lights;
};

// The D3D material after the colour sources are resolved (D3DMATERIAL9 or the vertex colour,
// per D3DRS_*MATERIALSOURCE). Specular is off (SPECULARENABLE = 0).
struct D3DMaterial {
  Vec3 diffuse{1.0f, 1.0f, 1.0f};  // Md
  float alpha = 1.0f;              // Md.a, the output alpha
  Vec3 ambient{1.0f, 1.0f, 1.0f};  // Ma
  Vec3 emissive{};                 // Me
  friend bool operator==(const D3DMaterial&, const D3DMaterial&) = default;
};

// An ordinary object (no part material; the white vertex colour with the surface translucency
// in alpha, or the default CMaterial): Md = Ma = 1, Me = the luminosity (CSurface luminosity or
// SetLuminosity), alpha = 1 − translucency.
ACLIGHT_API D3DMaterial object_material(float luminosity = 0.0f, float translucency = 0.0f);
// A static-baked env-cell vertex (burnedInStaticLights < 0): the emissive source is the vertex
// colour, so Me = the baked bytes as floats (float(byte·f255)); with no part material the
// scratch material's diffuse = ambient = diffuseVal = 1.0 (otherwise pass the part material, whose
// diffuse and ambient apply). Alpha is the material's.
ACLIGHT_API D3DMaterial baked_cell_material(Rgba8 baked, const D3DMaterial& part = D3DMaterial{});

// ---- The uniform block and the formula ----

// One light slot of the block (std140 struct, 80 bytes): everything per light the vertex
// formula needs, prepared once per frame on the CPU so that the shader does only +, −, ×, ÷,
// sqrt and comparisons.
struct HardwareLightSlot {
  Std140Vec4 position_range;  // xyz position, w range
  Std140Vec4 direction_type;  // xyz the unit Direction (float, x/|x| per component), w type
                              // (0 = slot off, else D3DLightType)
  Std140Vec4 diffuse;         // rgb Ld, w 0
  Std140Vec4 attenuation;     // attenuation0, 1, 2, spot falloff
  Std140Vec4 spot;            // x cos(theta/2), y cos(phi/2) (float of the double cosine), zw 0
  friend bool operator==(const HardwareLightSlot&, const HardwareLightSlot&) = default;
};
static_assert(sizeof(HardwareLightSlot) == 80);

// The block `HardwareLighting` of shaders/d3d_lighting.glsl (std140, 656 bytes).
struct HardwareLightingUbo {
  Std140Vec4 ambient;  // offset 0: D3DRS_AMBIENT as float(byte·f255), w = 1
  HardwareLightSlot lights[kHardwareLightSlots];  // offset 16, stride 80

  ACLIGHT_API static HardwareLightingUbo build(const D3DLightingState& state);
};
static_assert(offsetof(HardwareLightingUbo, ambient) == 0);
static_assert(offsetof(HardwareLightingUbo, lights) == 16);
static_assert(sizeof(HardwareLightingUbo) == 656);

// The D3D9 fixed-function per-vertex colour (no specular), in float, in this order (GLSL
// acl_d3d_lighting is the same operations; docs/interior.md "Hardware lights"):
//   nn = n.x*n.x + (n.y*n.y + n.z*n.z); len = sqrt(nn); n̂ = len > 0 ? n/len : 0  (NORMALIZENORMALS)
//   c = Me + Ma*Amb                                      per channel
//   each slot in order 0..7 that is on:
//     point, spot: l = P − V; d2 = l.x*l.x + (l.y*l.y + l.z*l.z); d = sqrt(d2)
//                  skip unless d <= range and d > 0; L̂ = l/d; att = 1/((a0 + a1*d) + a2*d2)
//     directional: L̂ = −D̂; att = 1
//     ndl = n̂.x*L̂.x + (n̂.y*L̂.y + n̂.z*L̂.z); skip unless ndl > 0
//     spot: rho = −(D̂·L̂) (same association); sf = rho > cosθ/2 ? 1 : rho <= cosφ/2 ? 0 :
//           pow((rho − cosφ/2)/(cosθ/2 − cosφ/2), falloff); skip when sf = 0
//     f = (ndl*att)*sf;  c += (Md*Ld)*f                   per channel
//   c = clamp(c, 0, 1) (NaN → 0); alpha = Md.a
// `position` and `normal` are in the frame the lights are in.
ACLIGHT_API Rgb d3d_light_vertex(const HardwareLightingUbo& lights, const D3DMaterial& material,
                                 Vec3 position, Vec3 normal);

// A batch: out[i] = d3d_light_vertex(lights, material_i, positions[i], normals[i]) where
// material_i is `material`, or baked_cell_material(baked[i], material) when `baked` is not empty
// (an env cell). Sizes must match (asserts).
ACLIGHT_API void d3d_light_vertices(const HardwareLightingUbo& lights, const D3DMaterial& material,
                                    std::span<const Vec3> positions, std::span<const Vec3> normals,
                                    std::span<const Rgba8> baked, std::span<Rgb> out);

}  // namespace aclight
