// Per-vertex Lambert lighting: the retail terrain and object formulas
// (CLandBlockStruct::calc_lighting, PrimD3DRender::UpdateLightsInternal,
// SmartBox::SetWorldAmbientLight; docs/lighting.md "retail-terrain", "retail-object";
// docs/interior.md "Ambient: SetWorldAmbientLight and the red-only switch"), the formulas other
// clients ship (for side-by-side comparison), and batch kernels. Flow (docs/architecture.md "The
// data flow"): LightingState + LightingModel → make_frame_lighting (once per relight) →
// light_vertex / light_vertices (per vertex). Formulas, operation order, the packed-normal encoding
// and the measured float-vs-double difference: docs/lighting.md.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "aclight/export.hpp"
#include "aclight/types.hpp"

namespace aclight {

// What a relight takes as input: the retail LScape globals after a light tick
// (LScape::set_landscape_lighting, docs/sky.md "SkyClock").
struct LightingState {
  float ambient_level = 0.4f;                // L, already >= 0.2 unless an override set it lower
  Color8 ambient_color{255, 255, 255, 255};  // A, bytes
  Vec3 sun{1.2f, 0.0f, 0.5f};  // S, points toward the light, NOT normalised: |S| = dir_bright
  Color8 sun_color{255, 255, 255, 255};  // C, bytes
};

// A linear colour, one float per channel (what retail stores per terrain vertex,
// CLandBlockStruct::calc_lighting, docs/lighting.md "retail-terrain").
struct Rgb {
  float r = 0.0f, g = 0.0f, b = 0.0f;
  friend bool operator==(const Rgb&, const Rgb&) = default;
};
// A vertex diffuse colour as bytes, in memory order r, g, b, a (one little-endian uint32 reads
// as 0xAABBGGRR, the GL_RGBA8 / unpackUnorm4x8 order).
struct Rgba8 {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  friend bool operator==(const Rgba8&, const Rgba8&) = default;
};

enum class LightingModelKind : std::uint8_t {
  // CLandBlockStruct::calc_lighting (docs/lighting.md "retail-terrain"): min(1, C/255·max(0, N·S) +
  // L·A/255)
  kRetailTerrain,
  // PrimD3DRender::UpdateLightsInternal (docs/lighting.md "retail-object"): D3D fixed function,
  // ambient L + 0.2·|S|, quantised
  kRetailObject,
  kSeed,           // the seed design note: floor on N·S and a |S| ambient term
  kLegacyTerrain,  // older clients' terrain
  kLegacyMesh,     // older clients' meshes, per pixel
  kLegacySky,      // older clients' sky
};

struct ACLIGHT_API LightingModel {
  LightingModelKind kind = LightingModelKind::kRetailTerrain;

  // retail-object: SetWorldAmbientLight scales only red (SmartBox::SetWorldAmbientLight,
  // docs/interior.md "Ambient: SetWorldAmbientLight and the red-only switch", [uncertain]); false
  // scales all three channels. `enclosed_cell` uses the fixed 0.2 white ambient of
  // CellManager::ChangePosition (docs/sky.md "SkyClock").
  bool red_only_ambient = true;
  bool enclosed_cell = false;

  // seed: per vertex min(dir_color·max(N·S, ndotl_floor) + ambient, 1),
  // ambient = (amb_bright + |S|·sun_ambient_scale)·amb_color.
  // legacy-terrain uses ndotl_floor too (its preset sets 0.08); the other kinds ignore it.
  float ndotl_floor = 0.08f;
  float sun_ambient_scale = 0.2f;

  // retail-object and legacy-sky: the material emissive (luminosity,
  // RenderDeviceD3D::SetCurrentMaterial, docs/interior.md "Hardware lights and materials"), added
  // to the ambient term. Zero for an ordinary object.
  Vec3 emissive{};

  // legacy-terrain, legacy-mesh, legacy-sky: the older clients computed cell_ambient =
  // amb_color·amb_bright once, at load time, and kept it all day. Unset (the default): the
  // ambient follows the LightingState of each relight. Set (see bake_cell_ambient): this value
  // is used instead of the state's, reproducing the stale "baked once" behaviour.
  std::optional<Rgb> baked_cell_ambient;

  // The preset for `kind` with default parameters.
  static LightingModel preset(LightingModelKind kind);
  // "retail-terrain", "retail-object", "seed", "legacy-terrain", "legacy-mesh", "legacy-sky".
  static std::optional<LightingModel> from_name(std::string_view name);
  std::string_view name() const;

  // A copy whose cell ambient is frozen at `at_load` (amb_color/255·amb_bright, float), the way
  // older clients baked it when a cell loaded. Only the legacy kinds read it.
  LightingModel bake_cell_ambient(const LightingState& at_load) const;
};

// Every preset name, in the order of LightingModelKind.
ACLIGHT_API std::span<const std::string_view> lighting_model_names();

// The per-frame constants, computed once per relight and never per vertex. Every model reduces
// to the same per-vertex form (operation order in light_vertex):
//   d = max(N·sun, ndotl_floor);   rgb = min(sun_rgb·d + ambient_rgb, ceiling)
// How each model fills these fields: docs/lighting.md "Presets".
struct FrameLighting {
  Vec3 sun;          // the vector dotted with N (retail terrain: S as is; objects: Ŝ)
  Vec3 sun_rgb;      // diffuse colour per unit N·sun
  Vec3 ambient_rgb;  // the ambient term, already multiplied for this frame
  float ndotl_floor = 0.0f;
  float ceiling = 1.0f;    // upper clamp per channel (+inf for formulas that do not clamp)
  bool per_pixel = false;  // legacy-mesh lights per pixel on the GPU; the CPU value is per vertex
  friend bool operator==(const FrameLighting&, const FrameLighting&) = default;
};

ACLIGHT_API FrameLighting make_frame_lighting(const LightingState& state,
                                              const LightingModel& model);

// The scalar reference: the definition every batch path and the GLSL path reproduce bit for bit.
// In float, no fused multiply-add, exactly in this order (docs/lighting.md "Operation order"):
//   dot = n.x*s.x + (n.y*s.y + n.z*s.z)      // GLSL dot() as llvmpipe evaluates it
//   d   = dot > floor ? dot : floor           // max(dot, floor)
//   c   = sun_rgb.c*d + ambient_rgb.c         // per channel: one multiply, then one add
//   c   = c < ceiling ? c : ceiling           // min(c, ceiling)
ACLIGHT_API Rgb light_vertex(const FrameLighting& frame, Vec3 normal);

// Float → byte as retail's vertex diffuse: clamp to [0, 1] (NaN → 0), then truncate, not round:
// byte = trunc(double(c)·255.0) (ACRender::landPolyDraw, docs/lighting.md "retail-terrain").
// Computed in float so GLSL can reproduce it exactly: k = floor(c·255f); byte = (c·256f − k >= c) ?
// k : k − 1 (docs/lighting.md "Bytes"). Alpha is 255.
ACLIGHT_API std::uint8_t to_byte(float c);
ACLIGHT_API Rgba8 to_rgba8(Rgb c);

// Normal layouts for the batch kernels.
struct NormalsSoA {
  std::span<const float> x, y, z;
};
// AoS: std::span<const Vec3>, xyz xyz ... (3 floats per vertex).
// Packed: one uint32 per vertex, three signed 8-bit components (snorm8): bits 0..7 = x,
// 8..15 = y, 16..23 = z, 24..31 unused (ignored when decoding, written 0 by pack_normal).
// Decoding, exactly (docs/lighting.md "Packed normals"):
//   component = float(int8) * float(1/127)     float(1/127) = 0x3C010204, one float multiply
// (-128, which pack_normal never writes, decodes to -1.0078740; GLSL must write the multiply
// out rather than use unpackSnorm4x8, which divides and clamps).
ACLIGHT_API Vec3 unpack_normal(std::uint32_t packed);
// Encoding: each component clamped to [-1, 1], times 127, rounded to nearest (ties away from 0).
ACLIGHT_API std::uint32_t pack_normal(Vec3 n);

struct BatchOptions {
  // 0: the pool's default (every hardware thread) for batches large enough to pay for it;
  // 1: the calling thread only; N: at most N threads.
  unsigned threads = 0;
  // RGBA8 outputs: write with non-temporal (streaming) stores, which bypass the caches and save
  // the read-for-ownership of the destination. kAuto streams batches whose output is at least
  // 64 MiB (bigger than any last-level cache); results are identical either way.
  enum class Stores : std::uint8_t { kAuto, kCached, kStreaming };
  Stores stores = Stores::kAuto;
};

// Batch lighting: out[i] = light_vertex(frame, normal i) (or to_rgba8 of it), bit for bit, for
// every layout, every SIMD target and any thread count. `out` must have as many elements as
// there are normals (SoA: x, y and z all of that size); a size mismatch is a precondition
// violation that stops the program in every build (ACLIGHT_CHECK, docs/architecture.md
// "Errors"). Input and output must not overlap.
ACLIGHT_API void light_vertices(const FrameLighting& frame, NormalsSoA normals, std::span<Rgb> out,
                                BatchOptions options = {});
ACLIGHT_API void light_vertices(const FrameLighting& frame, std::span<const Vec3> normals,
                                std::span<Rgb> out, BatchOptions options = {});
ACLIGHT_API void light_vertices(const FrameLighting& frame, NormalsSoA normals,
                                std::span<Rgba8> out, BatchOptions options = {});
ACLIGHT_API void light_vertices(const FrameLighting& frame, std::span<const Vec3> normals,
                                std::span<Rgba8> out, BatchOptions options = {});
ACLIGHT_API void light_vertices_packed(const FrameLighting& frame,
                                       std::span<const std::uint32_t> normals, std::span<Rgba8> out,
                                       BatchOptions options = {});
ACLIGHT_API void light_vertices_packed(const FrameLighting& frame,
                                       std::span<const std::uint32_t> normals, std::span<Rgb> out,
                                       BatchOptions options = {});

// The plain scalar loop (light_vertex per vertex, one thread, no SIMD): the baseline the
// benchmark compares against, and a reference for tests.
ACLIGHT_API void light_vertices_scalar(const FrameLighting& frame, std::span<const Vec3> normals,
                                       std::span<Rgb> out);
ACLIGHT_API void light_vertices_scalar_packed(const FrameLighting& frame,
                                              std::span<const std::uint32_t> normals,
                                              std::span<Rgba8> out);

// The SIMD target the batch kernels dispatch to on this machine, e.g. "AVX3", "AVX2", "SSE4",
// "EMU128" (Highway's names).
ACLIGHT_API std::string_view lighting_simd_target();

}  // namespace aclight
