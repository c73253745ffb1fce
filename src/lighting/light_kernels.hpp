// Private: the SIMD batch kernels (light_kernels.cpp, Google Highway with dynamic dispatch) and
// test hooks to pin the dispatch target. Every kernel computes exactly light_vertex (and
// to_rgba8) per element, in the order of docs/lighting.md "Operation order".
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "aclight/lighting.hpp"

namespace aclight::lighting_kernels {

// The per-frame constants as the kernels take them.
struct KernelFrame {
  float sx, sy, sz;  // sun
  float rr, rg, rb;  // sun_rgb
  float ar, ag, ab;  // ambient_rgb
  float floor, ceiling;
  float byte_ceiling;  // RGBA8 outputs: min(ceiling, 1), 0 for a NaN ceiling
  bool non_negative;   // no output channel can be negative (floor, sun_rgb, ambient >= 0)
};
KernelFrame kernel_frame(const FrameLighting& f);

// n elements from index 0 of each pointer. `stream`: RGBA8 output may use non-temporal stores
// (for batches much larger than the caches).
void soa_rgb(const KernelFrame& f, const float* x, const float* y, const float* z, float* out,
             std::size_t n);
void aos_rgb(const KernelFrame& f, const float* xyz, float* out, std::size_t n);
void packed_rgb(const KernelFrame& f, const std::uint32_t* in, float* out, std::size_t n);
void soa_rgba8(const KernelFrame& f, const float* x, const float* y, const float* z,
               std::uint8_t* out, std::size_t n, bool stream);
void aos_rgba8(const KernelFrame& f, const float* xyz, std::uint8_t* out, std::size_t n,
               bool stream);
void packed_rgba8(const KernelFrame& f, const std::uint32_t* in, std::uint8_t* out, std::size_t n,
                  bool stream);

// The Highway targets compiled into this library and supported by this CPU (HWY_* bits), best
// first, and the one the kernels currently dispatch to.
std::vector<std::int64_t> compiled_targets();
std::int64_t dispatched_target();
const char* target_name(std::int64_t target);
// Tests: restrict dispatch to `targets` (a mask of HWY_* bits); 0 restores normal dispatch.
void set_targets_for_test(std::int64_t targets);

}  // namespace aclight::lighting_kernels
