// Frames per second of the terrain render on the headless GL driver (llvmpipe here) at
// 1280×720 (issue 5), for the builtin landscape seen in perspective and from the top; the retail
// scene (issue 11: the 11 × 11 LOD window around the viewer, seen from inside it with retail's
// field of view and radial fog, black clear); and the CPU relight of the same vertices in the
// same run for scale; and the retail scene with retail terrain textures, once they are cached.
//   build/release/bench/bench_gpu --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#ifdef ACLIGHT_HAVE_GL
#include <map>
#include <memory>

#include "aclight/asset_cache.hpp"
#include "aclight/builtin_terrain.hpp"
#include "aclight/gl.hpp"
#include "aclight/land_surf_cache.hpp"
#include "aclight/landtex_merge.hpp"
#include "aclight/load_region.hpp"
#include "aclight/synthetic.hpp"
#include "aclight/synthetic_assets.hpp"
#include "aclight/synthetic_terrain_textures.hpp"

namespace aclight {
namespace {

AtmosphereSnapshot noon() {
  AtmosphereSnapshot s;
  s.amb_bright = 0.35f;
  s.amb_color_raw = Color8{230, 230, 255, 255};
  s.sun = Vec3{0.3f, -0.1f, 0.75f};
  s.dir_color_raw = Color8{250, 215, 151, 255};
  s.fog = FogState{true, 150.0f, 2400.0f, Color8{195, 200, 220, 255}};
  s.fog_on = true;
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

// The retail scene: the 11 × 11 window of builtin blocks around the viewer's block (0xAEB9),
// generated at its LOD rings (range(0) = 1) or all at full resolution (0), seen from 40 units
// above the centre of the viewer's block looking north-east and a little down, vertical field
// of view 67.5°, radial fog 150..2400.
void BM_RetailSceneFrame(benchmark::State& state) {
  GlContext* ctx = context();
  if (ctx == nullptr) {
    state.SkipWithError("no EGL device");
    return;
  }
  const bool lod = state.range(0) != 0;
  const auto table = synthetic_height_table();
  auto lbs = builtin_terrain(TerrainArea{0xA9, 0xB4, 11}, table);
  const TerrainScene scene = lod ? make_terrain_scene(*lbs, table, LodMode::kRetail, 0xAE, 0xB9)
                                 : make_terrain_scene(*lbs, table);
  constexpr int kW = 1280, kH = 720;
  auto renderer = TerrainRenderer::create(*ctx, scene, kW, kH);
  if (!renderer) {
    state.SkipWithError(renderer.error().message.c_str());
    return;
  }
  TerrainRenderSettings s;
  s.width = kW;
  s.height = kH;
  const float z = scene.bounds.max.z + 40.0f;
  s.camera = Camera::look_at(Vec3{1056.0f, 1056.0f, z}, Vec3{1656.0f, 1856.0f, z - 120.0f}, 67.5f,
                             float(kW) / kH);
  s.model = LightingModel::preset(LightingModelKind::kRetailTerrain);
  const AtmosphereSnapshot snap = noon();
  for (auto _ : state) {
    Status st = (*renderer)->draw(snap, s);
    if (!st) state.SkipWithError(st.error().message.c_str());
  }
  std::size_t vertices = 0, triangles = 0;
  for (const TerrainBlock& b : scene.blocks) {
    vertices += b.positions.size();
    triangles += b.triangles.size();
  }
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["vertices"] = static_cast<double>(vertices);
  state.counters["triangles"] = static_cast<double>(triangles);
  state.SetLabel(ctx->renderer());
}
BENCHMARK(BM_RetailSceneFrame)
    ->ArgNames({"lod"})
    ->Arg(1)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The full retail scene (issue 11 "Performance"; docs/gpu.md "Frame rate"): the 11 × 11 LOD
// window around block 0xAAB5 of the builtin landscape, the sky pass (the builtin region's Sunny
// day group at noon, sky meshes from `synth assets`, rebuilt every frame as GameSky::UseTime
// runs every frame) and the LandBlockInfo objects (house, trees), at 1280 × 720, from the
// demo's camera across the house.
void BM_RetailSceneFull(benchmark::State& state) {
  GlContext* ctx = context();
  if (ctx == nullptr) {
    state.SkipWithError("no EGL device");
    return;
  }
  auto region = load_region("builtin");
  auto dats = region ? build_synthetic_assets(*region) : Result<SyntheticAssetDats>(region.error());
  if (!dats) {
    state.SkipWithError(dats.error().message.c_str());
    return;
  }
  auto portal = DatFile::open_memory(dats->portal);
  auto cell = DatFile::open_memory(dats->cell);
  if (!portal || !cell) {
    state.SkipWithError("synthetic dats do not open");
    return;
  }
  auto assets = std::make_shared<const AssetCache>(std::move(*portal), std::move(*cell));
  const auto table = terrain_height_table(*region);
  auto lbs = builtin_terrain(TerrainArea{0xA5, 0xB0, 11}, table);
  const TerrainScene scene = make_terrain_scene(*lbs, table, LodMode::kRetail, 0xAA, 0xB5);
  auto retail = RetailScene::create(*ctx, assets);
  if (!retail) {
    state.SkipWithError(retail.error().message.c_str());
    return;
  }
  if (Status st = (*retail)->add_landblock_objects(scene); !st) {
    state.SkipWithError(st.error().message.c_str());
    return;
  }
  constexpr int kW = 1280, kH = 720;
  auto renderer = TerrainRenderer::create(*ctx, scene, kW, kH);
  if (!renderer) {
    state.SkipWithError(renderer.error().message.c_str());
    return;
  }
  Moment m;
  m.t = 0.5f;
  m.group = 0;
  auto snap = snapshot_at(*region, m);
  TerrainRenderSettings s;
  s.width = kW;
  s.height = kH;
  const float ox = scene.origin_x, oy = scene.origin_y;
  s.camera = Camera::look_at(Vec3{32655.0f - ox, 34770.0f - oy, 78.0f},
                             Vec3{32740.0f - ox, 34850.0f - oy, 50.0f}, 67.5f, float(kW) / kH);
  s.model = LightingModel::preset(LightingModelKind::kRetailTerrain);
  const bool sky = state.range(0) != 0;  // 0: objects and terrain only, for comparison
  s.sky = sky ? SkyMode::kRetail : SkyMode::kNone;
  s.scene = &(*retail)->draw_list();
  double now = 0.0;
  for (auto _ : state) {
    Status st =
        sky ? (*retail)->update_sky(*snap, scene, s.camera.eye, SkyPassContext{}, now) : Status{};
    if (st) st = (*renderer)->draw(*snap, s);
    if (!st) state.SkipWithError(st.error().message.c_str());
    now += 1.0 / 30.0;
  }
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["objects"] = static_cast<double>((*retail)->draw_list().objects.size());
  state.counters["sky_objects"] = static_cast<double>((*retail)->draw_list().sky_before.size());
  state.SetLabel(ctx->renderer());
}
BENCHMARK(BM_RetailSceneFull)
    ->ArgNames({"sky"})
    ->Arg(1)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The retail scene of BM_RetailSceneFrame with retail terrain textures (AlbedoMode::kRetail,
// docs/terrain-texture.md "Drawing"): the builtin region's TexMerge (base_tex_size 256) over its
// synthetic images, every cell's texture merged into a LandSurfCache and uploaded before timing
// starts (the textures are cached), then frames of the textured scene.
void BM_RetailSceneTexturedFrame(benchmark::State& state) {
  GlContext* ctx = context();
  if (ctx == nullptr) {
    state.SkipWithError("no EGL device");
    return;
  }
  const bool lod = state.range(0) != 0;
  const Region& region = builtin_region();
  const auto table = synthetic_height_table();
  auto lbs = builtin_terrain(TerrainArea{0xA9, 0xB4, 11}, table);
  const TerrainScene scene = lod ? make_terrain_scene(*lbs, table, LodMode::kRetail, 0xAE, 0xB9)
                                 : make_terrain_scene(*lbs, table);
  constexpr int kW = 1280, kH = 720;
  auto renderer = TerrainRenderer::create(*ctx, scene, kW, kH);
  if (!renderer) {
    state.SkipWithError(renderer.error().message.c_str());
    return;
  }
  auto records = std::make_shared<std::map<std::uint32_t, std::vector<std::uint8_t>>>();
  for (DatWriteRecord& r : synthetic_terrain_texture_records(region.terrain->land_surf.tex_merge,
                                                             region.terrain->terrain_types)) {
    (*records)[r.id] = std::move(r.bytes);
  }
  auto images = std::make_shared<DatTerrainImages>(
      RecordReader([records](std::uint32_t id) -> Result<std::vector<std::uint8_t>> {
        auto it = records->find(id);
        if (it == records->end()) return Error{ErrorCode::kNotFound, "no such record"};
        return it->second;
      }));
  LandSurfCache cache(TexMerger(region.terrain->land_surf.tex_merge, images));
  auto up = (*renderer)->upload_textures(cache);
  if (!up) {
    state.SkipWithError(up.error().message.c_str());
    return;
  }
  TerrainRenderSettings s;
  s.width = kW;
  s.height = kH;
  const float z = scene.bounds.max.z + 40.0f;
  s.camera = Camera::look_at(Vec3{1056.0f, 1056.0f, z}, Vec3{1656.0f, 1856.0f, z - 120.0f}, 67.5f,
                             float(kW) / kH);
  s.model = LightingModel::preset(LightingModelKind::kRetailTerrain);
  s.albedo = AlbedoMode::kRetail;
  const AtmosphereSnapshot snap = noon();
  for (auto _ : state) {
    Status st = (*renderer)->draw(snap, s);
    if (!st) state.SkipWithError(st.error().message.c_str());
  }
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["surfaces"] = static_cast<double>(up->surfaces);
  state.counters["texture_MiB"] = static_cast<double>(up->bytes) / (1024.0 * 1024.0);
  state.SetLabel(ctx->renderer());
}
BENCHMARK(BM_RetailSceneTexturedFrame)
    ->ArgNames({"lod"})
    ->Arg(1)
    ->Arg(0)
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
