// The static-light bake under Google Benchmark: a synthetic dungeon of 150 corridor cells
// (1,032,750 vertices, 8 wall torches per cell, every vertex evaluated against its cell's 8
// lights) baked by the batch path (SIMD, every thread), by the SIMD path on one thread, and by
// the plain scalar loop, in vertex·lights per second. BM_BakeRatio times the scalar loop and the
// batch path in the same iteration and reports their ratio (docs/interior.md "Benchmark").
#include <benchmark/benchmark.h>

#include <chrono>
#include <random>
#include <vector>

#include "aclight/static_light_bake.hpp"
#include "interior/corridor.hpp"

namespace {

using namespace aclight;

struct Cell {
  std::vector<std::vector<Vec3>> positions, normals;
  std::vector<std::vector<Rgba8>> out;
  std::vector<StaticLight> lights;
};

struct Dungeon {
  std::vector<Cell> cells;
  std::vector<BakeMesh> meshes;
  std::size_t vertex_lights = 0, vertices = 0;

  Dungeon() {
    const test::Corridor c = test::make_corridor(24.0f, 4, 3.0f);  // 8 torches
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> jitter(-0.3f, 0.3f);
    cells.resize(150);
    for (Cell& cell : cells) {
      for (const test::CorridorSurface& s : c.surfaces) {
        cell.positions.push_back(s.positions);  // each cell its own copy, as loaded cells have
        cell.normals.push_back(s.normals);
        cell.out.emplace_back(s.positions.size());
      }
      cell.lights = c.torches;
      for (StaticLight& l : cell.lights) {
        l.position.y += jitter(rng);
        l.intensity += jitter(rng);
      }
    }
    for (Cell& cell : cells) {
      for (std::size_t k = 0; k < cell.positions.size(); ++k) {
        meshes.push_back(BakeMesh{cell.positions[k], cell.normals[k], cell.lights, cell.out[k]});
        vertices += cell.positions[k].size();
        vertex_lights += cell.positions[k].size() * cell.lights.size();
      }
    }
  }

  void bake(unsigned threads) {
    bake_static_lights(meshes, BakeOptions{kStaticLightFactor, threads});
  }
  void bake_scalar() {
    for (const BakeMesh& m : meshes)
      bake_static_lights_scalar(m.positions, m.normals, m.lights, m.out);
  }
};

Dungeon& dungeon() {
  static Dungeon* d = new Dungeon();
  return *d;
}

enum Mode { kBatch, kSimdOneThread, kScalarLoop };

void BM_BakeDungeon(benchmark::State& state) {
  Dungeon& d = dungeon();
  const auto mode = static_cast<Mode>(state.range(0));
  for (auto _ : state) {
    if (mode == kBatch) d.bake(0);
    if (mode == kSimdOneThread) d.bake(1);
    if (mode == kScalarLoop) d.bake_scalar();
    benchmark::ClobberMemory();
  }
  state.counters["vertex_lights_per_s"] = benchmark::Counter(
      static_cast<double>(d.vertex_lights * state.iterations()), benchmark::Counter::kIsRate);
  state.counters["vertices"] = static_cast<double>(d.vertices);
  state.SetLabel(mode == kBatch           ? "batch, every thread"
                 : mode == kSimdOneThread ? "SIMD, 1 thread"
                                          : "plain scalar loop");
}
BENCHMARK(BM_BakeDungeon)
    ->DenseRange(kBatch, kScalarLoop)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// The scalar loop and the batch path timed in the same iteration: ratio = scalar / batch time.
void BM_BakeRatio(benchmark::State& state) {
  Dungeon& d = dungeon();
  double scalar_s = 0.0, batch_s = 0.0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    d.bake_scalar();
    benchmark::ClobberMemory();
    const auto t1 = std::chrono::steady_clock::now();
    d.bake(0);
    benchmark::ClobberMemory();
    const auto t2 = std::chrono::steady_clock::now();
    scalar_s += std::chrono::duration<double>(t1 - t0).count();
    batch_s += std::chrono::duration<double>(t2 - t1).count();
    state.SetIterationTime(std::chrono::duration<double>(t2 - t0).count());
  }
  const double vl = static_cast<double>(d.vertex_lights) * static_cast<double>(state.iterations());
  state.counters["scalar_vertex_lights_per_s"] = vl / scalar_s;
  state.counters["batch_vertex_lights_per_s"] = vl / batch_s;
  state.counters["ratio"] = scalar_s / batch_s;
  state.SetLabel(std::string(bake_simd_target()));
}
BENCHMARK(BM_BakeRatio)->UseManualTime()->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
