// Texture decoding against the cost of just writing its output (docs/assets.md "Performance"):
// decode_texture_into for 2048 × 2048 and 4096 × 4096 DXT1, DXT5 and INDEX16 textures (16 and 64
// MiB of RGBA8, beyond the caches, so memory-bound) timed in the same iteration as a memset and a
// memcpy of the same output buffer. `ratio_memset` and `ratio_memcpy` are decode time / baseline
// time. The phases are timed with the thread's CPU clock, not the wall clock, so that a busy
// shared machine (other builds preempting the benchmark) does not skew the ratios; a stalled
// memory access still counts as CPU time. Run: build/release/bench/bench_textures
#include <benchmark/benchmark.h>
#include <time.h>

#include <cstdlib>
#include <cstring>
#include <random>
#include <vector>

#include "aclight/texture.hpp"

namespace {

aclight::RenderSurface make_surface(aclight::PixelFormat format, std::uint32_t side) {
  aclight::RenderSurface s;
  s.id = 0x06000001u;
  s.width = s.height = side;
  s.format = format;
  s.default_palette_id = 0x04000001u;
  const std::uint64_t length = *aclight::render_surface_expected_length(format, side, side);
  s.data.resize(length);
  std::mt19937 rng(7);
  if (format == aclight::PixelFormat::kIndex16) {
    for (std::size_t i = 0; i < s.data.size(); i += 2) {
      const std::uint16_t v = static_cast<std::uint16_t>(rng() % 2048);
      s.data[i] = static_cast<std::uint8_t>(v);
      s.data[i + 1] = static_cast<std::uint8_t>(v >> 8);
    }
  } else {
    for (auto& b : s.data) b = static_cast<std::uint8_t>(rng());
  }
  return s;
}

const aclight::Palette& palette_2048() {
  static const aclight::Palette p = [] {
    aclight::Palette q{0x04000001u, {}};
    for (std::uint32_t i = 0; i < 2048; ++i)
      q.colors.push_back(0xFF000000u | (i * 2654435761u >> 8));
    return q;
  }();
  return p;
}

// Seconds of CPU time this thread has used.
double thread_seconds() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Each iteration: memset, memcpy, then the decode, all into the same output buffer.
void decode_vs_write(benchmark::State& state, aclight::PixelFormat format, bool clipmap) {
  const aclight::RenderSurface s = make_surface(format, static_cast<std::uint32_t>(state.range(0)));
  const aclight::Palette* palette =
      aclight::pixel_format_is_indexed(format) ? &palette_2048() : nullptr;
  aclight::TextureDecodeOptions options;
  options.clipmap = clipmap;
  aclight::RgbaImage image;
  if (!aclight::decode_texture_into(s, palette, options, image).ok()) std::abort();
  const std::size_t bytes = image.rgba.size();
  std::vector<std::uint8_t> source(bytes, 0x5A);
  double memset_s = 0, memcpy_s = 0, decode_s = 0;
  int fill = 0;
  for (auto _ : state) {
    const double t0 = thread_seconds();
    std::memset(image.rgba.data(), ++fill & 0xFF, bytes);
    benchmark::ClobberMemory();
    const double t1 = thread_seconds();
    std::memcpy(image.rgba.data(), source.data(), bytes);
    benchmark::ClobberMemory();
    const double t2 = thread_seconds();
    if (!aclight::decode_texture_into(s, palette, options, image).ok()) std::abort();
    benchmark::ClobberMemory();
    const double t3 = thread_seconds();
    memset_s += t1 - t0;
    memcpy_s += t2 - t1;
    decode_s += t3 - t2;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["decode_ms"] = 1e3 * decode_s / n;
  state.counters["memset_ms"] = 1e3 * memset_s / n;
  state.counters["memcpy_ms"] = 1e3 * memcpy_s / n;
  state.counters["ratio_memset"] = decode_s / memset_s;
  state.counters["ratio_memcpy"] = decode_s / memcpy_s;
  state.counters["decode_GBps"] = static_cast<double>(bytes) * n / decode_s / 1e9;
}

void BM_Dxt1VsWrite(benchmark::State& state) {
  decode_vs_write(state, aclight::PixelFormat::kDxt1, false);
}
void BM_Dxt5VsWrite(benchmark::State& state) {
  decode_vs_write(state, aclight::PixelFormat::kDxt5, false);
}
void BM_Index16VsWrite(benchmark::State& state) {
  decode_vs_write(state, aclight::PixelFormat::kIndex16, false);
}
void BM_Index16ClipmapVsWrite(benchmark::State& state) {
  decode_vs_write(state, aclight::PixelFormat::kIndex16, true);
}
BENCHMARK(BM_Dxt1VsWrite)->Arg(2048)->Arg(4096)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_Dxt5VsWrite)->Arg(2048)->Arg(4096)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_Index16VsWrite)->Arg(2048)->Arg(4096)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_Index16ClipmapVsWrite)
    ->Arg(2048)
    ->Arg(4096)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0);

// The allocating form, a fresh image per call (page faults of a new 16 MiB buffer included).
void BM_Dxt1Allocating(benchmark::State& state) {
  const aclight::RenderSurface s = make_surface(aclight::PixelFormat::kDxt1, 2048);
  for (auto _ : state) {
    auto img = aclight::decode_texture(s, nullptr);
    benchmark::DoNotOptimize(img);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * 2048 * 2048 * 4);
}
BENCHMARK(BM_Dxt1Allocating)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
