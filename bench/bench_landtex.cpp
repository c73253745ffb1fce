// One full-detail cell texture merge against the cost of just writing its bytes
// (docs/terrain-texture.md "Performance"): Dereth's shape (base_tex_size 1024, 512 x 512 A8R8G8B8
// terrain textures tiled 2 x 2, 512 x 512 alpha maps, replicate walk) for four cells: one type (the
// base copy only), the north side overlay of the grass, grass, dirt, dirt example
// (docs/terrain-texture.md "Worked examples"), the side overlay plus a road of the west-road
// example, and four types (three corner overlays). Each iteration times a memset and a memcpy of
// the 4 MiB composite, then TexMerger::build_into (tile, merge walks, the X8R8G8B8 copy and the
// RGBA image) and mip_levels_into (levels 1-3), both into buffers allocated before the loop (a
// fresh 4 MiB buffer costs more in page faults than the merge itself on the machines measured), all
// on the thread's CPU clock as bench_textures does. `ratio_memset` and `ratio_memcpy` are merge
// time / baseline time. Run: build/release/bench/bench_landtex
#include <benchmark/benchmark.h>
#include <time.h>

#include <cstdlib>
#include <cstring>
#include <memory>
#include <random>
#include <vector>

#include "aclight/landtex_merge.hpp"

namespace {

using namespace aclight;

double thread_seconds() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

TexMerge dereth_shape() {
  TexMerge m;
  m.base_tex_size = 1024;
  for (std::uint32_t i = 0; i < 4; ++i) m.corner_terrain_maps.push_back({8, 0x05001370u + i});
  m.side_terrain_maps.push_back({9, 0x05001441u});
  m.road_maps = {{9, 0x0500168Eu}, {10, 0x0500168Cu}, {8, 0x0500168Du}};
  for (std::uint32_t t = 0; t <= 32; ++t) {
    TMTerrainDesc d;
    d.terrain_type = t;
    d.tex.tex_gid = 0x05001400u + t;
    d.tex.tex_tiling = 2;
    m.terrain_desc.push_back(d);
  }
  return m;
}

std::shared_ptr<MemoryTerrainImages> random_images(const TexMerge& m) {
  auto images = std::make_shared<MemoryTerrainImages>();
  std::mt19937 rng(11);
  for (const TMTerrainDesc& d : m.terrain_desc) {
    TerrainColourImage c{d.tex.tex_gid, 512, 512, std::vector<std::uint8_t>(512 * 512 * 4)};
    for (auto& b : c.bgra) b = static_cast<std::uint8_t>(rng());
    if (!images->add_colour(std::move(c)).ok()) std::abort();
  }
  const auto alpha = [&](std::uint32_t id) {
    TerrainAlphaImage a{id, 512, 512, std::vector<std::uint8_t>(512 * 512)};
    for (auto& b : a.alpha) b = static_cast<std::uint8_t>(rng());
    if (!images->add_alpha(std::move(a)).ok()) std::abort();
  };
  for (const auto& a : m.corner_terrain_maps) alpha(a.texture_id);
  for (const auto& a : m.side_terrain_maps) alpha(a.texture_id);
  for (const auto& a : m.road_maps) alpha(a.texture_id);
  return images;
}

void merge_vs_write(benchmark::State& state, std::uint32_t pcode) {
  const TexMerge m = dereth_shape();
  TexMerger merger(m, random_images(m));
  const std::size_t bytes = 1024 * 1024 * 4;
  std::vector<std::uint8_t> out(bytes), source(bytes, 0x5A);
  MergedTexture t;
  std::vector<RgbaImage> levels;
  if (!merger.build_into(pcode, t).ok()) std::abort();  // buffers allocated once, outside
  mip_levels_into(t.image, levels);
  double memset_s = 0, memcpy_s = 0, merge_s = 0, mip_s = 0;
  int fill = 0;
  for (auto _ : state) {
    const double t0 = thread_seconds();
    std::memset(out.data(), ++fill & 0xFF, bytes);
    benchmark::ClobberMemory();
    const double t1 = thread_seconds();
    std::memcpy(out.data(), source.data(), bytes);
    benchmark::ClobberMemory();
    const double t2 = thread_seconds();
    if (!merger.build_into(pcode, t).ok()) std::abort();
    benchmark::DoNotOptimize(t.image.rgba.data());
    const double t3 = thread_seconds();
    mip_levels_into(t.image, levels);
    benchmark::DoNotOptimize(levels.back().rgba.data());
    const double t4 = thread_seconds();
    memset_s += t1 - t0;
    memcpy_s += t2 - t1;
    merge_s += t3 - t2;
    mip_s += t4 - t3;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["merge_ms"] = 1e3 * merge_s / n;
  state.counters["mips_ms"] = 1e3 * mip_s / n;
  state.counters["memset_ms"] = 1e3 * memset_s / n;
  state.counters["memcpy_ms"] = 1e3 * memcpy_s / n;
  state.counters["ratio_memset"] = merge_s / memset_s;
  state.counters["ratio_memcpy"] = merge_s / memcpy_s;
}

void BM_MergeOneType(benchmark::State& s) {
  merge_vs_write(s, 0x10008421u);
}
void BM_MergeNorthSide(benchmark::State& s) {
  merge_vs_write(s, 0x10008508u);
}
void BM_MergeSideAndRoad(benchmark::State& s) {
  merge_vs_write(s, 0x14108508u);
}
void BM_MergeFourTypes(benchmark::State& s) {
  merge_vs_write(s, 0x1000A1F4u);
}
BENCHMARK(BM_MergeOneType)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_MergeNorthSide)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_MergeSideAndRoad)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_MergeFourTypes)->Unit(benchmark::kMillisecond)->MinTime(1.0);

}  // namespace

BENCHMARK_MAIN();
