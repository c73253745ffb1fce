// The copy probe behind relight-world's bandwidth bound (docs/relight-world.md "Bound"): memcpy
// of a buffer far larger than the caches, split over the worker threads, best of a few runs.
// Bytes moved = bytes read + bytes written (2 × the buffer), the same accounting the stages use.
#include <chrono>
#include <cstring>
#include <vector>

#include "aclight/world.hpp"
#include "parallel.hpp"

namespace aclight {

double measure_copy_bandwidth(std::size_t bytes, unsigned threads, int repeats) {
  if (bytes < 4096) bytes = 4096;
  std::vector<unsigned char> src(bytes), dst(bytes);
  // Touch every page first so the probe measures copying, not page faults.
  std::memset(src.data(), 1, bytes);
  std::memset(dst.data(), 2, bytes);
  const unsigned t = world_detail::resolve_threads(threads);
  const std::size_t chunk = (bytes + t - 1) / t;
  double best = 0.0;
  for (int r = 0; r < repeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    world_detail::parallel_chunks(
        bytes, t, chunk,
        [&](std::size_t b, std::size_t e) { std::memcpy(dst.data() + b, src.data() + b, e - b); },
        [](std::size_t) {});
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (s > 0.0) best = std::max(best, 2.0 * static_cast<double>(bytes) / s);
  }
  return best;
}

}  // namespace aclight
