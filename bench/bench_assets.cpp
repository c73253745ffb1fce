// Decoding speed of the geometry asset records (docs/assets.md "Benchmarks"), on synthetic
// records shaped like typical end-of-retail data: records/s (items_per_second) and MB/s
// (bytes_per_second) per record type, plus triangulating the GfxObj; and every record of the
// `synth assets` portal and cell dats decoded, per record type, against a memcpy of the same bytes
// timed in the same iteration (BM_DecodeSyntheticDat/<type>; `ratio_memcpy` = decode time / copy
// time).
//
//   build/release/bench/bench_assets --benchmark_filter=Decode
#include <benchmark/benchmark.h>
#include <time.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <map>
#include <vector>

#include "aclight/asset_type.hpp"
#include "aclight/dat.hpp"
#include "aclight/env_cell.hpp"
#include "aclight/environment.hpp"
#include "aclight/gfxobj.hpp"
#include "aclight/landblock.hpp"
#include "aclight/landblock_info.hpp"
#include "aclight/load_region.hpp"
#include "aclight/palette.hpp"
#include "aclight/setup.hpp"
#include "aclight/surface.hpp"
#include "aclight/synthetic_assets.hpp"
#include "aclight/texture.hpp"

namespace {

using namespace aclight;

// A balanced drawing or physics tree over polygons [first, first + count): internal BPIN nodes
// split the range, LEAF nodes end it; drawing internal nodes list their range's first polygon,
// physics leaves their whole range.
std::int32_t build_tree(BspTree& t, BspTreeType type, std::uint16_t first, std::uint16_t count,
                        std::int32_t& leaf_index) {
  const auto index = static_cast<std::int32_t>(t.nodes.size());
  t.nodes.emplace_back();
  if (count <= 4) {
    BspNode& leaf = t.nodes.back();
    leaf.leaf_index = leaf_index++;
    if (type == BspTreeType::kPhysics) {
      leaf.solid = 1;
      leaf.sphere = Sphere{{1, 2, 3}, 4};
      for (std::uint16_t i = 0; i < count; ++i) leaf.polygons.push_back(first + i);
    }
    return index;
  }
  const std::uint16_t half = count / 2;
  const std::int32_t pos = build_tree(t, type, first, half, leaf_index);
  const std::int32_t neg = build_tree(t, type, first + half, count - half, leaf_index);
  BspNode& n = t.nodes[static_cast<std::size_t>(index)];
  n.tag = kBspBPIN;
  n.plane = Plane{{0, 0, 1}, -static_cast<float>(first)};
  n.pos_child = pos;
  n.neg_child = neg;
  n.sphere = Sphere{{0, 0, 0}, 10};
  if (type == BspTreeType::kDrawing) n.polygons = {first};
  return index;
}

// A grid mesh of quads with one UV set per vertex: n × n vertices, (n − 1)² quads.
void grid(std::vector<Vertex>& vertices, std::vector<Polygon>& polygons, int n, bool uvs) {
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) {
      const float fx = static_cast<float>(x), fy = static_cast<float>(y);
      vertices.push_back(Vertex{static_cast<std::uint16_t>(vertices.size()),
                                {fx, fy, 0},
                                {0, 0, 1},
                                {{fx / static_cast<float>(n), fy / static_cast<float>(n)}}});
    }
  }
  for (int y = 0; y + 1 < n; ++y) {
    for (int x = 0; x + 1 < n; ++x) {
      Polygon p;
      p.id = static_cast<std::uint16_t>(polygons.size());
      p.sides_type = (x + y) % 3 == 0 ? kSidesSame : kSidesSingle;
      const auto v = static_cast<std::uint16_t>(y * n + x);
      p.vertex_ids = {v, static_cast<std::uint16_t>(v + 1), static_cast<std::uint16_t>(v + n + 1),
                      static_cast<std::uint16_t>(v + n)};
      if (uvs) {
        p.pos_uv_indices = {0, 0, 0, 0};
      } else {
        p.stippling = kStipplingNoPosUvs;
      }
      polygons.push_back(p);
    }
  }
}

std::vector<std::uint8_t> synthetic_gfxobj() {
  GfxObj g;
  g.id = 0x01000100;
  g.surfaces = {0x08000001, 0x08000002};
  grid(g.vertices, g.polygons, 30, true);  // 900 vertices, 841 quads
  for (std::size_t i = 0; i < g.polygons.size(); i += 2) g.polygons[i].pos_surface = 1;
  std::vector<Vertex> unused;
  grid(unused, g.physics_polygons, 12, false);  // 121 physics quads over the same vertices
  for (Polygon& p : g.physics_polygons) p.pos_surface = p.neg_surface = -1;
  std::int32_t leaf = 0;
  build_tree(g.drawing_bsp, BspTreeType::kDrawing, 0, static_cast<std::uint16_t>(g.polygons.size()),
             leaf);
  leaf = 0;
  build_tree(g.physics_bsp, BspTreeType::kPhysics, 0,
             static_cast<std::uint16_t>(g.physics_polygons.size()), leaf);
  g.degrade_id = 0x11000100;
  return encode_gfxobj(g);
}

std::vector<std::uint8_t> synthetic_degrade() {
  GfxObjDegradeInfo d{0x11000100, {}};
  for (std::uint32_t i = 0; i < 4; ++i)
    d.degrades.push_back({0x01000100 + i, 1, 25.0f * i, 25.0f * i + 10, 25.0f * i + 25});
  return encode_gfxobj_degrade(d);
}

std::vector<std::uint8_t> synthetic_setup() {
  aclight::Setup s;
  s.id = 0x02000100;
  for (std::uint32_t i = 0; i < 20; ++i) {
    s.parts.push_back(0x01000100 + i);
    s.parent_index.push_back(i == 0 ? 0xFFFFFFFF : i - 1);
    s.default_scale.push_back({1, 1, 1});
  }
  for (std::uint32_t key : {0u, 0x65u, 0x79u}) {
    PlacementFrame pf;
    pf.key = key;
    for (std::size_t i = 0; i < s.parts.size(); ++i)
      pf.frame.frames.push_back(Frame{{static_cast<float>(i), 0, 1}, {}});
    pf.frame.hooks = {{1, 0, {0x2A, 0, 0, 0x0A}}, {22, 0, std::vector<std::uint8_t>(12, 0)}};
    s.placement_frames.push_back(pf);
  }
  s.cylspheres = {{{0, 0, 0}, 1, 2}};
  s.spheres = {{{0, 0, 1}, 1}, {{0, 0, 2}, 1}};
  LightInfo l;
  l.color = 0xFFFAC800;
  l.intensity = 100;
  l.falloff = 5;
  s.lights = {l, l};
  return encode_setup(s);
}

std::vector<std::uint8_t> synthetic_environment() {
  Environment e{0x0D000100, {}};
  for (std::uint32_t k = 0; k < 8; ++k) {
    CellStruct c;
    c.id = k;
    grid(c.vertices, c.polygons, 7, true);  // 49 vertices, 36 quads
    c.portals = {0, 5};
    c.physics_polygons = c.polygons;
    BspNode leaf;
    c.cell_bsp.nodes = {leaf};
    std::int32_t index = 0;
    build_tree(c.physics_bsp, BspTreeType::kPhysics, 0,
               static_cast<std::uint16_t>(c.physics_polygons.size()), index);
    index = 0;
    build_tree(c.drawing_bsp, BspTreeType::kDrawing, 0,
               static_cast<std::uint16_t>(c.polygons.size()), index);
    c.has_drawing_bsp = 1;
    e.cell_structs.push_back(std::move(c));
  }
  return encode_environment(e);
}

std::vector<std::uint8_t> synthetic_env_cell() {
  EnvCell c;
  c.id = c.cell_id = 0xA9B40105;
  c.flags = kEnvCellSeenOutside;
  for (std::uint16_t i = 0; i < 8; ++i) c.surfaces.push_back(0x100 + i);
  c.environment_id = 0x100;
  c.cell_struct = 3;
  for (std::uint16_t i = 0; i < 4; ++i)
    c.portals.push_back({0, i, static_cast<std::uint16_t>(0x106 + i), 0});
  for (std::uint16_t i = 0; i < 40; ++i) c.visible_cells.push_back(0x100 + i);
  for (std::uint32_t i = 0; i < 10; ++i) c.static_objects.push_back({0x02000100 + i, Frame{}});
  return encode_env_cell(c);
}

std::vector<std::uint8_t> synthetic_landblock_info() {
  LandBlockInfo info;
  info.id = 0xA9B4FFFE;
  info.num_cells = 40;
  for (std::uint32_t i = 0; i < 30; ++i) info.objects.push_back({0x02000100 + i, Frame{}});
  for (std::uint32_t b = 0; b < 3; ++b) {
    BuildInfo bi;
    bi.model_id = 0x01000200 + b;
    for (std::uint16_t p = 0; p < 4; ++p)
      bi.portals.push_back({1, static_cast<std::uint16_t>(0x100 + p), 0, {0x100, 0x101, 0x102}});
    info.buildings.push_back(bi);
  }
  info.restrictions = {{0xA9B40100, 0x7F000001}};
  return encode_landblock_info(info);
}

template <class Decode>
void run_decode(benchmark::State& state, const std::vector<std::uint8_t>& record, Decode decode) {
  for (auto _ : state) {
    auto r = decode(record);
    if (!r.ok()) state.SkipWithError("decode failed");
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * record.size()));
  state.counters["record_bytes"] = static_cast<double>(record.size());
}

void BM_DecodeGfxObj(benchmark::State& state) {
  static const auto record = synthetic_gfxobj();
  run_decode(state, record, [](const auto& b) { return decode_gfxobj(b); });
}
void BM_DecodeGfxObjDegrade(benchmark::State& state) {
  static const auto record = synthetic_degrade();
  run_decode(state, record, [](const auto& b) { return decode_gfxobj_degrade(b); });
}
void BM_DecodeSetup(benchmark::State& state) {
  static const auto record = synthetic_setup();
  run_decode(state, record, [](const auto& b) { return decode_setup(b); });
}
void BM_DecodeEnvironment(benchmark::State& state) {
  static const auto record = synthetic_environment();
  run_decode(state, record, [](const auto& b) { return decode_environment(b); });
}
void BM_DecodeEnvCell(benchmark::State& state) {
  static const auto record = synthetic_env_cell();
  run_decode(state, record, [](const auto& b) { return decode_env_cell(b); });
}
void BM_DecodeLandBlockInfo(benchmark::State& state) {
  static const auto record = synthetic_landblock_info();
  run_decode(state, record, [](const auto& b) { return decode_landblock_info(b); });
}

void BM_TriangulateGfxObj(benchmark::State& state) {
  static const GfxObj g = decode_gfxobj(synthetic_gfxobj()).value();
  std::size_t triangles = 0;
  for (auto _ : state) {
    TriangleMesh mesh = triangulate(g);
    triangles = 0;
    for (const auto& s : mesh.subsets) triangles += s.triangle_count();
    benchmark::DoNotOptimize(mesh);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  state.counters["triangles"] = static_cast<double>(triangles);
}

// --- every record of the synthetic portal dat ----------------------------------------------

struct TypeRecords {
  std::vector<std::uint32_t> ids;
  std::vector<std::vector<std::uint8_t>> bytes;
  std::size_t total = 0;
};

// The `synth assets` portal and cell dats, built in memory and read back through DatFile, by
// type (the two dats' types do not overlap).
const std::map<AssetType, TypeRecords>& portal_records() {
  static const std::map<AssetType, TypeRecords> records = [] {
    auto dats = build_synthetic_assets(builtin_region());
    if (!dats) std::abort();
    std::map<AssetType, TypeRecords> out;
    for (auto* bytes : {&dats->portal, &dats->cell}) {
      auto dat = DatFile::open_memory(std::move(*bytes), "synthetic dat");
      if (!dat) std::abort();
      const DatKind kind = dat_kind_of_data_set(dat->header().data_set);
      const auto entries = *dat->entries();
      for (const DatEntry& e : entries) {
        TypeRecords& t = out[asset_type_of(e.id, kind)];
        t.ids.push_back(e.id);
        t.bytes.push_back(*dat->read(e));
        t.total += t.bytes.back().size();
      }
    }
    return out;
  }();
  return records;
}

const Palette& synthetic_palette() {
  static const Palette p = *decode_palette(portal_records().at(AssetType::kPalette).bytes.at(0));
  return p;
}

bool decode_one(AssetType type, std::uint32_t id, const std::vector<std::uint8_t>& b) {
  switch (type) {
    case AssetType::kGfxObj:
      return decode_gfxobj(b).ok();
    case AssetType::kGfxObjDegrade:
      return decode_gfxobj_degrade(b).ok();
    case AssetType::kSetup:
      return decode_setup(b).ok();
    case AssetType::kPalette:
      return decode_palette(b).ok();
    case AssetType::kSurfaceTexture:
      return decode_surface_texture(b).ok();
    case AssetType::kRenderSurface:
      return decode_render_surface(b).ok();
    case AssetType::kSurface:
      return decode_surface(b, id).ok();
    case AssetType::kEnvironment:
      return decode_environment(b).ok();
    case AssetType::kRegion:
      return decode_region(b).ok();
    case AssetType::kLandblock:
      return decode_landblock(b).ok();
    case AssetType::kLandblockInfo:
      return decode_landblock_info(b).ok();
    case AssetType::kEnvCell:
      return decode_env_cell(b).ok();
    default:
      return false;
  }
}

double thread_seconds() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Each iteration decodes every record of `type` `reps` times (with `pixels`, RenderSurfaces are
// also decoded to RGBA through the synthetic palette) and then copies the same bytes as many
// times; the phases are timed with the thread's CPU clock as in bench_textures. `reps` makes
// each phase at least 256 KiB of records, so the clock reads (about a microsecond) do not count.
void BM_DecodeSyntheticDat(benchmark::State& state, AssetType type, bool pixels) {
  const TypeRecords& t = portal_records().at(type);
  std::vector<std::uint8_t> src, dst(t.total);
  for (const auto& b : t.bytes) src.insert(src.end(), b.begin(), b.end());
  RgbaImage image;
  const std::size_t reps = std::max<std::size_t>(1, (std::size_t{256} << 10) / t.total);
  double decode_s = 0, copy_s = 0;
  for (auto _ : state) {
    const double t0 = thread_seconds();
    for (std::size_t k = 0; k < reps * t.ids.size(); ++k) {
      const std::size_t i = k % t.ids.size();
      if (pixels) {
        auto rs = decode_render_surface(t.bytes[i]);
        if (!rs || !decode_texture_into(*rs, &synthetic_palette(), {}, image).ok()) {
          state.SkipWithError("decode failed");
          return;
        }
      } else if (!decode_one(type, t.ids[i], t.bytes[i])) {
        state.SkipWithError("decode failed");
        return;
      }
    }
    const double t1 = thread_seconds();
    for (std::size_t k = 0; k < reps; ++k) {
      std::memcpy(dst.data(), src.data(), src.size());
      benchmark::ClobberMemory();
    }
    const double t2 = thread_seconds();
    decode_s += t1 - t0;
    copy_s += t2 - t1;
  }
  const double n = static_cast<double>(state.iterations() * reps);
  state.counters["records"] = static_cast<double>(t.ids.size());
  state.counters["bytes"] = static_cast<double>(t.total);
  state.counters["records_per_s"] = n * static_cast<double>(t.ids.size()) / decode_s;
  state.counters["MiB_per_s"] = n * static_cast<double>(t.total) / decode_s / (1 << 20);
  state.counters["memcpy_MiB_per_s"] = n * static_cast<double>(t.total) / copy_s / (1 << 20);
  state.counters["ratio_memcpy"] = decode_s / copy_s;
}

BENCHMARK_CAPTURE(BM_DecodeSyntheticDat, gfxobj, AssetType::kGfxObj, false);
BENCHMARK_CAPTURE(BM_DecodeSyntheticDat, gfxobj_degrade, AssetType::kGfxObjDegrade, false);
BENCHMARK_CAPTURE(BM_DecodeSyntheticDat, setup, AssetType::kSetup, false);
BENCHMARK_CAPTURE(BM_DecodeSyntheticDat, palette, AssetType::kPalette, false);
BENCHMARK_CAPTURE(BM_DecodeSyntheticDat, surface_texture, AssetType::kSurfaceTexture, false);
BENCHMARK_CAPTURE(BM_DecodeSyntheticDat, render_surface, AssetType::kRenderSurface, false);
BENCHMARK_CAPTURE(BM_DecodeSyntheticDat, render_surface_pixels, AssetType::kRenderSurface, true);
BENCHMARK_CAPTURE(BM_DecodeSyntheticDat, surface, AssetType::kSurface, false);
BENCHMARK_CAPTURE(BM_DecodeSyntheticDat, environment, AssetType::kEnvironment, false);
BENCHMARK_CAPTURE(BM_DecodeSyntheticDat, region, AssetType::kRegion, false);
// The cell dat's types, through the same loop.
BENCHMARK_CAPTURE(BM_DecodeSyntheticDat, landblock, AssetType::kLandblock, false);
BENCHMARK_CAPTURE(BM_DecodeSyntheticDat, landblock_info, AssetType::kLandblockInfo, false);
BENCHMARK_CAPTURE(BM_DecodeSyntheticDat, env_cell, AssetType::kEnvCell, false);

BENCHMARK(BM_DecodeGfxObj);
BENCHMARK(BM_DecodeGfxObjDegrade);
BENCHMARK(BM_DecodeSetup);
BENCHMARK(BM_DecodeEnvironment);
BENCHMARK(BM_DecodeEnvCell);
BENCHMARK(BM_DecodeLandBlockInfo);
BENCHMARK(BM_TriangulateGfxObj);

}  // namespace

BENCHMARK_MAIN();
