// light_vertices: the batch entry points. Every path computes exactly light_vertex (and
// to_rgba8) per vertex; see light_kernels.cpp for the SIMD kernels.
#include <cassert>

#include "aclight/lighting.hpp"

namespace aclight {

namespace {

template <class Load, class Out>
void run_scalar(const FrameLighting& f, std::size_t n, Load load, Out out) {
  for (std::size_t i = 0; i < n; ++i) out(i, light_vertex(f, load(i)));
}

}  // namespace

void light_vertices(const FrameLighting& frame, NormalsSoA normals, std::span<Rgb> out,
                    BatchOptions) {
  assert(normals.x.size() == out.size() && normals.y.size() == out.size() &&
         normals.z.size() == out.size());
  run_scalar(
      frame, out.size(),
      [&](std::size_t i) {
        return Vec3{normals.x[i], normals.y[i], normals.z[i]};
      },
      [&](std::size_t i, Rgb c) { out[i] = c; });
}

void light_vertices(const FrameLighting& frame, std::span<const Vec3> normals, std::span<Rgb> out,
                    BatchOptions) {
  assert(normals.size() == out.size());
  run_scalar(
      frame, out.size(), [&](std::size_t i) { return normals[i]; },
      [&](std::size_t i, Rgb c) { out[i] = c; });
}

void light_vertices(const FrameLighting& frame, NormalsSoA normals, std::span<Rgba8> out,
                    BatchOptions) {
  assert(normals.x.size() == out.size() && normals.y.size() == out.size() &&
         normals.z.size() == out.size());
  run_scalar(
      frame, out.size(),
      [&](std::size_t i) {
        return Vec3{normals.x[i], normals.y[i], normals.z[i]};
      },
      [&](std::size_t i, Rgb c) { out[i] = to_rgba8(c); });
}

void light_vertices(const FrameLighting& frame, std::span<const Vec3> normals, std::span<Rgba8> out,
                    BatchOptions) {
  assert(normals.size() == out.size());
  run_scalar(
      frame, out.size(), [&](std::size_t i) { return normals[i]; },
      [&](std::size_t i, Rgb c) { out[i] = to_rgba8(c); });
}

void light_vertices_packed(const FrameLighting& frame, std::span<const std::uint32_t> normals,
                           std::span<Rgba8> out, BatchOptions) {
  assert(normals.size() == out.size());
  run_scalar(
      frame, out.size(), [&](std::size_t i) { return unpack_normal(normals[i]); },
      [&](std::size_t i, Rgb c) { out[i] = to_rgba8(c); });
}

void light_vertices_packed(const FrameLighting& frame, std::span<const std::uint32_t> normals,
                           std::span<Rgb> out, BatchOptions) {
  assert(normals.size() == out.size());
  run_scalar(
      frame, out.size(), [&](std::size_t i) { return unpack_normal(normals[i]); },
      [&](std::size_t i, Rgb c) { out[i] = c; });
}

std::string_view lighting_simd_target() {
  return "scalar";
}

}  // namespace aclight
