// Per-vertex Lambert lighting: the retail terrain and object formulas (spec retail-behaviour
// §4.9, §5.3, §5.4), the formulas other clients ship (for side-by-side comparison), and batch
// kernels. Flow (DESIGN.md): LightingState + LightingModel → make_frame_lighting (once per relight)
// → light_vertex / light_vertices (per vertex).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "aclight/types.hpp"

namespace aclight {

// What a relight takes as input: the retail LScape globals after a light tick (spec §3.4).
struct LightingState {
  float ambient_level = 0.4f;  // L, already >= 0.2 unless an override set it lower
  Color8 ambient_color{255, 255, 255, 255};  // A, bytes
  Vec3 sun{1.2f, 0.0f, 0.5f};  // S, points toward the light, NOT normalised: |S| = dir_bright
  Color8 sun_color{255, 255, 255, 255};  // C, bytes
};

enum class LightingModelKind : std::uint8_t {
  kRetailTerrain,  // spec §4.9: min(1, C/255·max(0, N·S) + L·A/255)
  kRetailObject,   // spec §5: D3D fixed function, ambient L + 0.2·|S|, quantised
  kSeed,           // the seed design note: floor on N·S and a |S| ambient term
  kLegacyTerrain,  // older clients' terrain
  kLegacyMesh,     // older clients' meshes, per pixel
  kLegacySky,      // older clients' sky
};

struct LightingModel {
  LightingModelKind kind = LightingModelKind::kRetailTerrain;

  // retail-object: SetWorldAmbientLight scales only red (spec §5.4, [uncertain]); false scales
  // all three channels. `enclosed_cell` uses the fixed 0.2 white ambient of spec §3.7.
  bool red_only_ambient = true;
  bool enclosed_cell = false;

  // seed: per vertex min(dir_color·max(N·S, ndotl_floor) + ambient, 1),
  // ambient = (amb_bright + |S|·sun_ambient_scale)·amb_color.
  float ndotl_floor = 0.08f;
  float sun_ambient_scale = 0.2f;

  // legacy-sky: the material emissive added to the ambient.
  Vec3 emissive{};

  // The preset for `kind` with default parameters.
  static LightingModel preset(LightingModelKind kind);
  // "retail-terrain", "retail-object", "seed", "legacy-terrain", "legacy-mesh", "legacy-sky".
  static std::optional<LightingModel> from_name(std::string_view name);
  std::string_view name() const;
};

// Every preset name, in the order of LightingModelKind.
std::span<const std::string_view> lighting_model_names();

// The per-frame constants, computed once per relight and never per vertex. Every model reduces
// to the same per-vertex form (operation order in light_vertex):
//   d = max(N·sun, ndotl_floor);   rgb = min(sun_rgb·d + ambient_rgb, ceiling)
struct FrameLighting {
  Vec3 sun;          // the vector dotted with N (retail terrain: S as is; objects: Ŝ)
  Vec3 sun_rgb;      // diffuse colour per unit N·sun
  Vec3 ambient_rgb;  // the ambient term, already multiplied for this frame
  float ndotl_floor = 0.0f;
  float ceiling = 1.0f;    // upper clamp per channel (+inf for formulas that do not clamp)
  bool per_pixel = false;  // legacy-mesh lights per pixel on the GPU; the CPU value is per vertex
};

FrameLighting make_frame_lighting(const LightingState& state, const LightingModel& model);

struct Rgb {
  float r = 0.0f, g = 0.0f, b = 0.0f;
  friend bool operator==(const Rgb&, const Rgb&) = default;
};
struct Rgba8 {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  friend bool operator==(const Rgba8&, const Rgba8&) = default;
};

// The scalar reference: the definition every batch path and the GLSL path reproduce bit for bit.
Rgb light_vertex(const FrameLighting& frame, Vec3 normal);
// Float → byte as retail's vertex diffuse: truncation, not rounding (spec §4.10 item 3).
Rgba8 to_rgba8(Rgb c);

// Normal layouts for the batch kernels.
struct NormalsSoA {
  std::span<const float> x, y, z;
};
// AoS: xyz xyz ... (3 floats per vertex).
// Packed: one uint32 per vertex, encoding in docs/lighting.md (decoded exactly as unpack_normal).
Vec3 unpack_normal(std::uint32_t packed);

struct BatchOptions {
  unsigned threads = 0;  // 0: use the pool's default (hardware concurrency) for large batches
};

void light_vertices(const FrameLighting& frame, NormalsSoA normals, std::span<Rgb> out,
                    BatchOptions options = {});
void light_vertices(const FrameLighting& frame, std::span<const Vec3> normals, std::span<Rgb> out,
                    BatchOptions options = {});
void light_vertices(const FrameLighting& frame, NormalsSoA normals, std::span<Rgba8> out,
                    BatchOptions options = {});
void light_vertices(const FrameLighting& frame, std::span<const Vec3> normals,
                    std::span<Rgba8> out, BatchOptions options = {});
void light_vertices_packed(const FrameLighting& frame, std::span<const std::uint32_t> normals,
                           std::span<Rgba8> out, BatchOptions options = {});
void light_vertices_packed(const FrameLighting& frame, std::span<const std::uint32_t> normals,
                           std::span<Rgb> out, BatchOptions options = {});

}  // namespace aclight
