// Lighting kernels under Google Benchmark: compute throughput on hot data (one thread), one
// 81-vertex landblock per call, the whole world (5,267,025 vertices) on every thread, and a
// memcpy probe of the same traffic so that ratios come from the same run. The headline figures
// (median world relight against the bandwidth bound) come from `aclight bench --json`.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "aclight/copy_probe.hpp"
#include "aclight/lighting.hpp"

namespace {

using namespace aclight;

constexpr std::size_t kWorld = 255 * 255 * 81;

FrameLighting noon() {
  LightingState s;
  s.ambient_level = 0.35f;
  s.ambient_color = Color8{230, 230, 255, 255};
  s.sun = Vec3{0.0f, 0.0f, 0.8f};
  s.sun_color = Color8{250, 215, 151, 255};
  return make_frame_lighting(s, LightingModel::preset(LightingModelKind::kRetailTerrain));
}

struct Data {
  explicit Data(std::size_t n) : aos(n), x(n), y(n), z(n), packed(n), rgb(n), rgba(n) {
    std::mt19937 gen(1);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (std::size_t i = 0; i < n; ++i) {
      Vec3 v{u(gen), u(gen), std::abs(u(gen)) + 0.1f};
      const float len = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
      v = Vec3{v.x / len, v.y / len, v.z / len};
      aos[i] = v;
      x[i] = v.x;
      y[i] = v.y;
      z[i] = v.z;
      packed[i] = pack_normal(v);
    }
  }
  NormalsSoA soa() const { return {x, y, z}; }
  std::vector<Vec3> aos;
  std::vector<float> x, y, z;
  std::vector<std::uint32_t> packed;
  std::vector<Rgb> rgb;
  std::vector<Rgba8> rgba;
};

enum Layout { kPackedRgba8, kSoaRgba8, kAosRgba8, kPackedRgb, kSoaRgb, kAosRgb, kScalar };
constexpr std::size_t kBytesPerVertex[] = {8, 16, 16, 16, 24, 24, 8};

void run(Layout l, const FrameLighting& f, Data& d, BatchOptions o) {
  switch (l) {
    case kPackedRgba8:
      return light_vertices_packed(f, d.packed, d.rgba, o);
    case kSoaRgba8:
      return light_vertices(f, d.soa(), std::span<Rgba8>(d.rgba), o);
    case kAosRgba8:
      return light_vertices(f, std::span<const Vec3>(d.aos), std::span<Rgba8>(d.rgba), o);
    case kPackedRgb:
      return light_vertices_packed(f, d.packed, d.rgb, o);
    case kSoaRgb:
      return light_vertices(f, d.soa(), std::span<Rgb>(d.rgb), o);
    case kAosRgb:
      return light_vertices(f, std::span<const Vec3>(d.aos), std::span<Rgb>(d.rgb), o);
    case kScalar:
      return light_vertices_scalar_packed(f, d.packed, d.rgba);
  }
}

// Hot data, one thread: the kernels' compute cost per vertex.
void BM_Hot(benchmark::State& state) {
  const auto layout = static_cast<Layout>(state.range(0));
  Data d(static_cast<std::size_t>(state.range(1)));
  const FrameLighting f = noon();
  for (auto _ : state) {
    run(layout, f, d, {.threads = 1});
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(1));
}
BENCHMARK(BM_Hot)->ArgsProduct(
    {{kPackedRgba8, kSoaRgba8, kAosRgba8, kPackedRgb, kSoaRgb, kAosRgb, kScalar}, {81, 8192}});

// The whole world on every thread, against a memcpy of the same traffic.
void BM_World(benchmark::State& state) {
  const auto layout = static_cast<Layout>(state.range(0));
  static Data* d = new Data(kWorld);
  const FrameLighting f = noon();
  for (auto _ : state) {
    run(layout, f, *d, {});
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(state.iterations() * kBytesPerVertex[layout] * kWorld);
}
BENCHMARK(BM_World)
    ->DenseRange(kPackedRgba8, kAosRgb)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// The copy probe (aclight/copy_probe.hpp) over half the packed → RGBA8 traffic (read 21 MB +
// write 21 MB), one thread.
void BM_CopyProbe(benchmark::State& state) {
  std::vector<std::uint8_t> src(kWorld * 4, 7), dst(kWorld * 4, 0);
  for (auto _ : state) {
    aclight::timed_copy(src, dst, 1);
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(state.iterations() * 8 * kWorld);
}
BENCHMARK(BM_CopyProbe)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
