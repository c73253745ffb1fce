// The static-light bake of env-cell walls (D3DPolyRender::SetStaticLightingVertexColors and
// calc_point_light): per vertex, the sum over the cell's static lights of a wrapped, 1/d²,
// linearly faded point-light term (and an unclamped directional term), clamped and truncated to
// the vertex diffuse bytes. Retail evaluates it on the CPU in x87 double with floats at its
// stores; aclight does the same, bit-identically on every SIMD target and thread count. The
// formula, its rounding points and the figures: docs/interior.md "The static-light bake".
#pragma once

#include <cstddef>
#include <span>
#include <string_view>

#include "aclight/export.hpp"
#include "aclight/lighting.hpp"
#include "aclight/static_light.hpp"

namespace aclight {

// static_light_factor: the baked range is float(falloff × factor).
inline constexpr double kStaticLightFactor = 1.3;

struct BakeOptions {
  // The range factor (a client global, static_light_factor). Retail prints 1.3; whether the
  // global is a float (1.2999999523…) or a double is not settled: pass double(1.3f) for the
  // former (docs/interior.md "Switches").
  double static_light_factor = kStaticLightFactor;
  // 0: the worker pool (every hardware thread) for batches large enough to pay for it; 1: the
  // calling thread only; N: at most N threads. Results are identical for every value.
  unsigned threads = 0;
};

// The scalar reference for one vertex: the definition every batch path reproduces bit for bit.
// Point lights (calc_point_light), in this order (f() = rounded to float):
//   D = f(L − V) per component;  d2 = f((Dz² + Dy²) + Dx²);  dist = f(sqrt(d2))
//   range = f(falloff × factor);  lit only if dist < range
//   s = ((N·D) + 0.5·dist)·(1/1.5)      N·D = (Nx·Dx + Ny·Dy) + Nz·Dz, all double
//   lit only if s > 0;  a = s/dist if d2 ≤ 1, else s/(d2·dist)
//   w = a·((1 − dist/range)·intensity);  channel c: r_c = f(r_c + min(w·color_c, color_c))
// Directional lights: k = (Lx·Nx + Ly·Ny) + Lz·Nz; if k > 0, r_c = f(r_c + color_c·(k·intensity))
// with no per-light clamp. Spot lights are ignored. Then r_c is clamped to [0, 1] (NaN → 0) and
// truncated: byte = trunc(r_c·255) (to_byte). Alpha 255.
ACLIGHT_API Rgba8 bake_static_light_vertex(Vec3 position, Vec3 normal,
                                           std::span<const StaticLight> lights,
                                           const BakeOptions& options = {});
// The same before the bytes: the float accumulators r, g, b (unclamped).
ACLIGHT_API Rgb bake_static_light_vertex_float(Vec3 position, Vec3 normal,
                                               std::span<const StaticLight> lights,
                                               const BakeOptions& options = {});

// One mesh: out[i] = bake_static_light_vertex(positions[i], normals[i], lights), bit for bit,
// SIMD (Google Highway, dispatched at run time) and threaded for large meshes. positions,
// normals and out must have the same size (asserts); outputs must not overlap inputs.
ACLIGHT_API void bake_static_lights(std::span<const Vec3> positions, std::span<const Vec3> normals,
                                    std::span<const StaticLight> lights, std::span<Rgba8> out,
                                    const BakeOptions& options = {});

// Many meshes at once (every cell of a dungeon, each with its own lights): the meshes are spread
// over the worker pool. Each is baked exactly as bake_static_lights would.
struct BakeMesh {
  std::span<const Vec3> positions;
  std::span<const Vec3> normals;
  std::span<const StaticLight> lights;
  std::span<Rgba8> out;
};
ACLIGHT_API void bake_static_lights(std::span<const BakeMesh> meshes,
                                    const BakeOptions& options = {});

// The plain scalar loop (bake_static_light_vertex per vertex, one thread, no SIMD): the
// benchmark's baseline and a reference for tests.
ACLIGHT_API void bake_static_lights_scalar(std::span<const Vec3> positions,
                                           std::span<const Vec3> normals,
                                           std::span<const StaticLight> lights,
                                           std::span<Rgba8> out, const BakeOptions& options = {});

// The SIMD target the bake dispatches to on this machine (Highway's name, e.g. "AVX3").
ACLIGHT_API std::string_view bake_simd_target();

}  // namespace aclight
