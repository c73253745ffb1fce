// Private: the bake's per-light constants, shared by the scalar reference (bake_reference.cpp)
// and the SIMD kernels (bake_kernels.cpp) so both start from the same floats.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "aclight/static_light_bake.hpp"

namespace aclight::bake_detail {

// 1/(0.75 + 0.75) and (0.75 + 0.75 − 1.0): the wrap constants calc_point_light prints, doubles.
inline constexpr double kWrapScale = 1.0 / 1.5;
inline constexpr double kWrapBias = 0.5;

struct BakeLight {
  enum Kind : std::uint8_t { kPoint, kDirectional };
  Kind kind;
  float x, y, z;  // point: position; directional: direction
  float r, g, b;  // colour
  float intensity;
  float range;  // point: float(falloff × factor)
};

// The lights the bake uses, in order: spot lights dropped, ranges computed.
std::vector<BakeLight> prepare_lights(std::span<const StaticLight> lights, const BakeOptions& o);

// The float accumulators of one vertex over prepared lights (the reference).
void bake_vertex(const BakeLight* lights, std::size_t count, Vec3 p, Vec3 n, float rgb[3]);

// SIMD: n vertices from index 0 of each pointer; every output identical to bake_vertex + to_byte.
void bake_simd(const BakeLight* lights, std::size_t count, const Vec3* positions,
               const Vec3* normals, Rgba8* out, std::size_t n);
std::int64_t bake_dispatched_target();

}  // namespace aclight::bake_detail
