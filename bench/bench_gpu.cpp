// Frames per second of the terrain render on the headless GL driver (llvmpipe here) at
// 1280×720 (issue 5), for the builtin landscape seen in perspective and from the top, with the
// CPU relight of the same vertices in the same run for scale.
//   build/release/bench/bench_gpu --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#ifdef ACLIGHT_HAVE_GL
#include <memory>

#include "aclight/builtin_terrain.hpp"
#include "aclight/gl.hpp"
#include "aclight/synthetic.hpp"

namespace aclight {
namespace {

AtmosphereSnapshot noon() {
  AtmosphereSnapshot s;
  s.amb_bright = 0.35f;
  s.amb_color_raw = Color8{230, 230, 255, 255};
  s.sun = Vec3{0.3f, -0.1f, 0.75f};
  s.dir_color_raw = Color8{250, 215, 151, 255};
  s.fog = FogState{true, 150.0f, 2400.0f, Color8{195, 200, 220, 255}};
  return s;
}

GlContext* context() {
  static auto ctx = GlContext::create();
  return ctx ? ctx->get() : nullptr;
}

void BM_TerrainFrame(benchmark::State& state) {
  GlContext* ctx = context();
  if (ctx == nullptr) {
    state.SkipWithError("no EGL device");
    return;
  }
  const int blocks = static_cast<int>(state.range(0));
  const bool perspective = state.range(1) != 0;
  const auto table = synthetic_height_table();
  auto lbs = builtin_terrain(TerrainArea{0xA9, 0xB4, blocks}, table);
  const TerrainScene scene = make_terrain_scene(*lbs, table);
  constexpr int kW = 1280, kH = 720;
  auto renderer = TerrainRenderer::create(*ctx, scene, kW, kH);
  if (!renderer) {
    state.SkipWithError(renderer.error().message.c_str());
    return;
  }
  TerrainRenderSettings s;
  s.width = kW;
  s.height = kH;
  s.camera = perspective ? Camera::perspective_view(scene, float(kW) / kH) : Camera::top(scene);
  s.model = LightingModel::preset(LightingModelKind::kRetailTerrain);
  const AtmosphereSnapshot snap = noon();
  for (auto _ : state) {
    Status st = (*renderer)->draw(snap, s);  // ends with glFinish: the frame is complete
    if (!st) state.SkipWithError(st.error().message.c_str());
  }
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["vertices"] = static_cast<double>(scene.blocks.size() * 81);
  state.SetLabel(ctx->renderer());
}
BENCHMARK(BM_TerrainFrame)
    ->ArgNames({"blocks", "perspective"})
    ->Args({4, 1})
    ->Args({8, 1})
    ->Args({4, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The CPU relight of the same vertex count (8×8 blocks), for scale.
void BM_CpuRelight(benchmark::State& state) {
  const auto table = synthetic_height_table();
  auto lbs = builtin_terrain(TerrainArea{0xA9, 0xB4, 8}, table);
  const TerrainScene scene = make_terrain_scene(*lbs, table);
  std::vector<Vec3> normals;
  for (const auto& b : scene.blocks)
    normals.insert(normals.end(), b.vertex_normals.begin(), b.vertex_normals.end());
  std::vector<Rgba8> out(normals.size());
  const FrameLighting f = make_frame_lighting(
      noon().lighting(), LightingModel::preset(LightingModelKind::kRetailTerrain));
  for (auto _ : state) {
    light_vertices(f, std::span<const Vec3>(normals), std::span<Rgba8>(out));
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["relights_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_CpuRelight)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace aclight
#endif

BENCHMARK_MAIN();
