// light_vertices: the batch entry points. They check sizes, split large batches over the thread
// pool (common/parallel.hpp) and call the dispatched SIMD kernels (light_kernels.cpp). Every path
// computes exactly light_vertex (and to_rgba8) per vertex, whatever the split or the target.
#include <algorithm>
#include <cassert>

#include "aclight/lighting.hpp"
#include "common/parallel.hpp"
#include "lighting/light_kernels.hpp"

namespace aclight {

namespace {

namespace k = lighting_kernels;
using detail::ThreadPool;

// Below this many vertices one thread does the whole batch (waking the pool costs more).
constexpr std::size_t kParallelMin = std::size_t{1} << 16;
// Chunks start on multiples of this many vertices, so every chunk begins on a cache line in
// every layout (64 vertices = 256 bytes of packed normals or RGBA8).
constexpr std::size_t kChunkAlign = 64;
// With BatchOptions::Stores::kAuto, RGBA8 batches writing at least this many bytes use
// non-temporal (streaming) stores.
constexpr std::size_t kStreamMinBytes = std::size_t{64} << 20;
// Work is cut into tasks of at most this many vertices (256 KiB of packed normals: a task's
// input and output fit the L2 cache), handed out dynamically to the pool's threads.
constexpr std::size_t kTaskVertices = std::size_t{1} << 16;

template <class Fn>
void parallel(std::size_t n, BatchOptions options, Fn fn) {
  unsigned threads = 1;
  if (n >= kParallelMin && options.threads != 1) {
    ThreadPool& pool = ThreadPool::instance();
    threads = options.threads == 0 ? pool.size() : std::min(options.threads, pool.size());
  }
  if (threads <= 1) {
    fn(std::size_t{0}, n);
    return;
  }
  // At least 4 tasks per thread so a descheduled thread delays little; chunk starts aligned.
  std::size_t per = std::min(kTaskVertices, (n + 4 * threads - 1) / (4 * threads));
  per = (per + kChunkAlign - 1) / kChunkAlign * kChunkAlign;
  const auto tasks = static_cast<unsigned>((n + per - 1) / per);
  ThreadPool::instance().run(tasks, threads, [&](unsigned t) {
    const std::size_t begin = per * t;
    fn(begin, std::min(per, n - begin));
  });
}

const float* floats(std::span<const Vec3> v) {
  return reinterpret_cast<const float*>(v.data());
}
float* floats(std::span<Rgb> v) {
  return reinterpret_cast<float*>(v.data());
}
std::uint8_t* bytes(std::span<Rgba8> v) {
  return reinterpret_cast<std::uint8_t*>(v.data());
}
bool stream_for(std::span<Rgba8> out, BatchOptions o) {
  switch (o.stores) {
    case BatchOptions::Stores::kCached:
      return false;
    case BatchOptions::Stores::kStreaming:
      return true;
    case BatchOptions::Stores::kAuto:
      break;
  }
  return out.size() * sizeof(Rgba8) >= kStreamMinBytes;
}

static_assert(sizeof(Vec3) == 3 * sizeof(float) && sizeof(Rgb) == 3 * sizeof(float) &&
                  sizeof(Rgba8) == 4,
              "the kernels read Vec3/Rgb as 3 packed floats and Rgba8 as 4 bytes");

}  // namespace

void light_vertices(const FrameLighting& frame, NormalsSoA normals, std::span<Rgb> out,
                    BatchOptions options) {
  assert(normals.x.size() == out.size() && normals.y.size() == out.size() &&
         normals.z.size() == out.size());
  const k::KernelFrame f = k::kernel_frame(frame);
  parallel(out.size(), options, [&](std::size_t b, std::size_t n) {
    k::soa_rgb(f, normals.x.data() + b, normals.y.data() + b, normals.z.data() + b,
               floats(out) + 3 * b, n);
  });
}

void light_vertices(const FrameLighting& frame, std::span<const Vec3> normals, std::span<Rgb> out,
                    BatchOptions options) {
  assert(normals.size() == out.size());
  const k::KernelFrame f = k::kernel_frame(frame);
  parallel(out.size(), options, [&](std::size_t b, std::size_t n) {
    k::aos_rgb(f, floats(normals) + 3 * b, floats(out) + 3 * b, n);
  });
}

void light_vertices(const FrameLighting& frame, NormalsSoA normals, std::span<Rgba8> out,
                    BatchOptions options) {
  assert(normals.x.size() == out.size() && normals.y.size() == out.size() &&
         normals.z.size() == out.size());
  const k::KernelFrame f = k::kernel_frame(frame);
  const bool stream = stream_for(out, options);
  parallel(out.size(), options, [&](std::size_t b, std::size_t n) {
    k::soa_rgba8(f, normals.x.data() + b, normals.y.data() + b, normals.z.data() + b,
                 bytes(out) + 4 * b, n, stream);
  });
}

void light_vertices(const FrameLighting& frame, std::span<const Vec3> normals, std::span<Rgba8> out,
                    BatchOptions options) {
  assert(normals.size() == out.size());
  const k::KernelFrame f = k::kernel_frame(frame);
  const bool stream = stream_for(out, options);
  parallel(out.size(), options, [&](std::size_t b, std::size_t n) {
    k::aos_rgba8(f, floats(normals) + 3 * b, bytes(out) + 4 * b, n, stream);
  });
}

void light_vertices_packed(const FrameLighting& frame, std::span<const std::uint32_t> normals,
                           std::span<Rgba8> out, BatchOptions options) {
  assert(normals.size() == out.size());
  const k::KernelFrame f = k::kernel_frame(frame);
  const bool stream = stream_for(out, options);
  parallel(out.size(), options, [&](std::size_t b, std::size_t n) {
    k::packed_rgba8(f, normals.data() + b, bytes(out) + 4 * b, n, stream);
  });
}

void light_vertices_packed(const FrameLighting& frame, std::span<const std::uint32_t> normals,
                           std::span<Rgb> out, BatchOptions options) {
  assert(normals.size() == out.size());
  const k::KernelFrame f = k::kernel_frame(frame);
  parallel(out.size(), options, [&](std::size_t b, std::size_t n) {
    k::packed_rgb(f, normals.data() + b, floats(out) + 3 * b, n);
  });
}

std::string_view lighting_simd_target() {
  return k::target_name(k::dispatched_target());
}

}  // namespace aclight
