// The copy probe (aclight/copy_probe.hpp): the one implementation behind `aclight bench`,
// `aclight relight-world` and bench_lighting.
#include "aclight/copy_probe.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstring>
#include <thread>
#include <vector>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "common/check.hpp"
#include "common/parallel.hpp"

namespace aclight {

namespace {

using Clock = std::chrono::steady_clock;

// Copies [b, e) with non-temporal stores: a memcpy head up to the destination's 16-byte
// alignment, 16-byte streaming stores, a memcpy tail.
void stream_copy(const std::uint8_t* src, std::uint8_t* dst, std::size_t n) {
#if defined(__SSE2__)
  const std::size_t head =
      std::min(n, (16 - (reinterpret_cast<std::uintptr_t>(dst) & 15)) & std::uintptr_t{15});
  std::memcpy(dst, src, head);
  const std::size_t blocks = (n - head) / 16;
  auto* d = reinterpret_cast<__m128i*>(dst + head);
  const auto* s = reinterpret_cast<const __m128i*>(src + head);
  for (std::size_t i = 0; i < blocks; ++i) _mm_stream_si128(d + i, _mm_loadu_si128(s + i));
  _mm_sfence();
  const std::size_t done = head + blocks * 16;
  std::memcpy(dst + done, src + done, n - done);
#else
  std::memcpy(dst, src, n);
#endif
}

}  // namespace

double timed_copy(std::span<const std::uint8_t> src, std::span<std::uint8_t> dst, unsigned threads,
                  bool streaming) {
  ACLIGHT_CHECK(src.size() == dst.size(), "source and destination sizes differ");
  const unsigned t = detail::resolve_threads(threads);
  const std::size_t bytes = src.size();
  std::atomic<bool> go{false};
  std::vector<Clock::time_point> end(t);
  // Shares start on 64-byte boundaries (cache lines) relative to the buffers.
  const std::size_t per = (bytes / t + 63) / 64 * 64;
  auto work = [&](unsigned i) {
    while (!go.load(std::memory_order_acquire)) {
    }
    const std::size_t b = std::min(bytes, per * i), e = std::min(bytes, per * (i + 1));
    if (streaming) {
      stream_copy(src.data() + b, dst.data() + b, e - b);
    } else if (e > b) {
      std::memcpy(dst.data() + b, src.data() + b, e - b);
    }
    end[i] = Clock::now();
  };
  std::vector<std::thread> pool;
  pool.reserve(t - 1);
  for (unsigned i = 1; i < t; ++i) pool.emplace_back(work, i);
  std::this_thread::sleep_for(std::chrono::milliseconds(2));  // let the threads reach the spin
  const Clock::time_point start = Clock::now();
  go.store(true, std::memory_order_release);
  work(0);
  for (auto& th : pool) th.join();
  Clock::time_point last = start;
  for (const auto e : end) last = std::max(last, e);
  return std::chrono::duration<double>(last - start).count();
}

double measure_copy_bandwidth(std::size_t bytes, unsigned threads, int repeats) {
  bytes = std::max<std::size_t>(bytes, 4096);
  std::vector<std::uint8_t> src(bytes), dst(bytes);
  // Touch every page first so the probe measures copying, not page faults.
  std::memset(src.data(), 1, bytes);
  std::memset(dst.data(), 2, bytes);
  double best = 0.0;
  for (int r = 0; r < repeats; ++r) {
    const double s = timed_copy(src, dst, threads, false);
    if (s > 0.0) best = std::max(best, 2.0 * static_cast<double>(bytes) / s);
  }
  return best;
}

}  // namespace aclight
