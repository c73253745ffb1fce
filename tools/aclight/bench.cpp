// `aclight bench [--json] [--repeats N] [--threads N]`: relights the whole world (65,025
// landblocks × 81 vertices = 5,267,025 vertices, synthetic normals) with every batch layout,
// measures the machine's memory bandwidth with a copy probe in the same run (interleaved with
// the relights), and reports the fastest layout against the bandwidth bound, plus the per-
// landblock time and the plain scalar loop. Method and figures: docs/lighting.md "Benchmark".
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "aclight/copy_probe.hpp"
#include "aclight/lighting.hpp"
#include "command.hpp"
#include "median.hpp"

inline namespace ACLIGHT_FILE_LOCAL {

using Clock = std::chrono::steady_clock;
constexpr std::size_t kLandblocks = 255 * 255;
constexpr std::size_t kVertices = kLandblocks * 81;  // 5,267,025

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

using aclight::cli::median;

// 64-byte aligned, zero-filled (so every page is touched before timing) buffer.
template <class T>
struct Buffer {
  explicit Buffer(std::size_t n)
      : size(n), data(static_cast<T*>(::operator new[](n * sizeof(T) + 64, std::align_val_t{64}))) {
    std::memset(static_cast<void*>(data), 0, n * sizeof(T) + 64);
  }
  ~Buffer() { ::operator delete[](data, std::align_val_t{64}); }
  Buffer(const Buffer&) = delete;
  Buffer& operator=(const Buffer&) = delete;
  std::span<T> span() { return {data, size}; }
  std::span<const T> cspan() const { return {data, size}; }
  std::size_t size;
  T* data;
};

// Synthetic terrain normals: each landblock a patch of rolling hills, normal of
// z = a·sin(x/k)·cos(y/k) per vertex (unit length, z > 0).
std::vector<aclight::Vec3> synthetic_normals() {
  std::vector<aclight::Vec3> n(kVertices);
  for (std::size_t blk = 0; blk < kLandblocks; ++blk) {
    const double bx = static_cast<double>(blk / 255) * 8, by = static_cast<double>(blk % 255) * 8;
    for (std::size_t v = 0; v < 81; ++v) {
      const double x = bx + static_cast<double>(v / 9), y = by + static_cast<double>(v % 9);
      const double dx = 0.9 * std::cos(x / 7.0) * std::cos(y / 5.0);
      const double dy = -0.9 * std::sin(x / 7.0) * std::sin(y / 5.0) * 1.4;
      const double len = std::sqrt(dx * dx + dy * dy + 1.0);
      n[blk * 81 + v] = aclight::Vec3{static_cast<float>(-dx / len), static_cast<float>(-dy / len),
                                      static_cast<float>(1.0 / len)};
    }
  }
  return n;
}

struct Layout {
  std::string name;
  std::size_t bytes_per_vertex;  // read + written
  std::function<void()> run;
  std::vector<double> ms;
};

int run_bench(bool json, int repeats, unsigned threads_opt) {
  using namespace aclight;
  LightingState state;  // Dereth "Sunny" noon-like (docs/sky.md "The builtin region" key 0.61)
  state.ambient_level = 0.35f;
  state.ambient_color = Color8{230, 230, 255, 255};
  state.sun = Vec3{0.0f, 0.0f, 0.8f};
  state.sun_color = Color8{250, 215, 151, 255};
  const FrameLighting frame =
      make_frame_lighting(state, LightingModel::preset(LightingModelKind::kRetailTerrain));
  const BatchOptions opt{threads_opt};

  const std::vector<Vec3> normals = synthetic_normals();
  Buffer<std::uint32_t> packed(kVertices);
  Buffer<float> sx(kVertices), sy(kVertices), sz(kVertices);
  Buffer<Vec3> aos(kVertices);
  for (std::size_t i = 0; i < kVertices; ++i) {
    packed.data[i] = pack_normal(normals[i]);
    sx.data[i] = normals[i].x;
    sy.data[i] = normals[i].y;
    sz.data[i] = normals[i].z;
    aos.data[i] = normals[i];
  }
  Buffer<Rgba8> rgba(kVertices);
  Buffer<Rgb> rgb(kVertices);
  const NormalsSoA soa{sx.cspan(), sy.cspan(), sz.cspan()};

  std::vector<Layout> layouts;
  BatchOptions cached = opt, streaming = opt;
  cached.stores = BatchOptions::Stores::kCached;
  streaming.stores = BatchOptions::Stores::kStreaming;
  layouts.push_back({"packed_snorm8_to_rgba8",
                     4 + 4,
                     [&] { light_vertices_packed(frame, packed.cspan(), rgba.span(), cached); },
                     {}});
  layouts.push_back({"packed_snorm8_to_rgba8_streaming_stores",
                     4 + 4,
                     [&] { light_vertices_packed(frame, packed.cspan(), rgba.span(), streaming); },
                     {}});
  layouts.push_back(
      {"soa_float_to_rgba8", 12 + 4, [&] { light_vertices(frame, soa, rgba.span(), opt); }, {}});
  layouts.push_back({"aos_float_to_rgba8",
                     12 + 4,
                     [&] { light_vertices(frame, aos.cspan(), rgba.span(), opt); },
                     {}});
  layouts.push_back({"packed_snorm8_to_rgb_float",
                     4 + 12,
                     [&] { light_vertices_packed(frame, packed.cspan(), rgb.span(), opt); },
                     {}});
  layouts.push_back({"soa_float_to_rgb_float",
                     12 + 12,
                     [&] { light_vertices(frame, soa, rgb.span(), opt); },
                     {}});
  layouts.push_back({"aos_float_to_rgb_float",
                     12 + 12,
                     [&] { light_vertices(frame, aos.cspan(), rgb.span(), opt); },
                     {}});

  // The copy probe moves as many bytes as the packed → RGBA8 relight does (read half, write
  // half), with the same thread count, once with memcpy and once with streaming stores; the
  // faster is the machine's bandwidth (the stricter bound).
  const unsigned threads =
      threads_opt == 0 ? std::max(1u, std::thread::hardware_concurrency()) : threads_opt;
  const std::size_t probe_bytes = kVertices * 4;
  Buffer<std::uint8_t> probe_src(probe_bytes), probe_dst(probe_bytes);
  std::memset(probe_src.data, 0x5A, probe_bytes);
  std::vector<double> copy_ms, stream_ms;

  for (int warm = 0; warm < 3; ++warm) {
    for (auto& l : layouts) l.run();
    aclight::timed_copy(probe_src.cspan(), probe_dst.span(), threads, false);
    aclight::timed_copy(probe_src.cspan(), probe_dst.span(), threads, true);
  }
  for (int r = 0; r < repeats; ++r) {
    for (auto& l : layouts) {
      const auto t0 = Clock::now();
      l.run();
      l.ms.push_back(ms_since(t0));
    }
    copy_ms.push_back(1e3 *
                      aclight::timed_copy(probe_src.cspan(), probe_dst.span(), threads, false));
    stream_ms.push_back(1e3 *
                        aclight::timed_copy(probe_src.cspan(), probe_dst.span(), threads, true));
  }
  const double copy_med = median(copy_ms), stream_med = median(stream_ms);
  const double probe_ms = std::min(copy_med, stream_med);
  const double probe_traffic = 2.0 * static_cast<double>(probe_bytes);  // read + write
  const double bandwidth = probe_traffic / (probe_ms * 1e-3);           // bytes per second

  // Per landblock: one 81-vertex call (one thread, hot cache), many times.
  std::vector<double> block_us;
  {
    const auto in = packed.cspan().subspan(0, 81);
    const auto out = rgba.span().subspan(0, 81);
    for (int r = 0; r < std::max(5, repeats); ++r) {
      constexpr int kCalls = 20000;
      const auto t0 = Clock::now();
      for (int i = 0; i < kCalls; ++i) {
        light_vertices_packed(frame, in.subspan(0, 81), out, {.threads = 1});
      }
      block_us.push_back(ms_since(t0) * 1000.0 / kCalls);
    }
  }
  // The whole world one landblock call at a time (one thread).
  std::vector<double> world_by_block_ms;
  for (int r = 0; r < std::max(3, repeats / 4); ++r) {
    const auto t0 = Clock::now();
    for (std::size_t blk = 0; blk < kLandblocks; ++blk) {
      light_vertices_packed(frame, packed.cspan().subspan(blk * 81, 81),
                            rgba.span().subspan(blk * 81, 81), {.threads = 1});
    }
    world_by_block_ms.push_back(ms_since(t0));
  }
  // The plain scalar loop (light_vertex + to_rgba8 per vertex, one thread).
  std::vector<double> scalar_ms;
  for (int r = 0; r < std::max(3, repeats / 4); ++r) {
    const auto t0 = Clock::now();
    light_vertices_scalar_packed(frame, packed.cspan(), rgba.span());
    scalar_ms.push_back(ms_since(t0));
  }

  const Layout* best = &layouts[0];
  for (const auto& l : layouts) {
    if (median(l.ms) < median(best->ms)) best = &l;
  }
  const double best_ms = median(best->ms);
  const double best_bytes = static_cast<double>(best->bytes_per_vertex * kVertices);
  const double bound_ms = best_bytes / bandwidth * 1e3;

  nlohmann::json out;
  out["relight_world"] = {
      {"vertices", kVertices},
      {"bytes", static_cast<std::uint64_t>(best_bytes)},
      {"ms", best_ms},
      {"bandwidth_bound_ms", bound_ms},
      {"ratio", best_ms / bound_ms},
      {"threads", threads},
      {"layout", best->name},
      {"simd_target", std::string(lighting_simd_target())},
      {"repeats", repeats},
      {"min_ms", *std::min_element(best->ms.begin(), best->ms.end())},
      {"per_landblock_us", median(block_us)},
      {"world_by_landblock_calls_ms", median(world_by_block_ms)},
      {"scalar_ms", median(scalar_ms)},
      {"scalar_layout", "packed_snorm8_to_rgba8, light_vertex + to_rgba8 per vertex, 1 thread"},
  };
  out["bandwidth_probe"] = {
      {"bytes", static_cast<std::uint64_t>(probe_traffic)},
      {"memcpy_ms", copy_med},
      {"streaming_copy_ms", stream_med},
      {"gb_per_s", bandwidth * 1e-9},
      {"threads", threads},
  };
  nlohmann::json per_layout = nlohmann::json::object();
  for (const auto& l : layouts) {
    const double bytes = static_cast<double>(l.bytes_per_vertex * kVertices);
    per_layout[l.name] = {{"bytes", static_cast<std::uint64_t>(bytes)},
                          {"ms", median(l.ms)},
                          {"bandwidth_bound_ms", bytes / bandwidth * 1e3}};
  }
  out["layouts"] = per_layout;

  if (json) {
    std::cout << out.dump() << "\n";
  } else {
    std::cout << "relight world: " << kVertices << " vertices, " << best->name << ", " << threads
              << " threads, " << lighting_simd_target() << "\n"
              << "  median " << best_ms << " ms; bandwidth bound " << bound_ms << " ms ("
              << bandwidth * 1e-9 << " GB/s copy probe); ratio " << best_ms / bound_ms << "\n"
              << "  per landblock (81 vertices): " << median(block_us) << " us\n"
              << "  scalar loop: " << median(scalar_ms) << " ms\n";
    for (const auto& l : layouts) {
      std::cout << "  " << l.name << ": " << median(l.ms) << " ms\n";
    }
  }
  return 0;
}

aclight::cli::CommandRegistrar reg{
    "bench", "relight the whole world and compare with the memory bandwidth", [](CLI::App& app) {
      auto json = std::make_shared<bool>(false);
      auto repeats = std::make_shared<int>(21);
      auto threads = std::make_shared<unsigned>(0);
      app.add_flag("--json", *json, "print one JSON object");
      app.add_option("--repeats", *repeats, "timed runs per measurement (median)")
          ->check(CLI::Range(1, 1000));
      app.add_option("--threads", *threads, "threads (0: all)");
      return aclight::cli::Runner{[=] { return run_bench(*json, *repeats, *threads); }};
    }};

}  // namespace ACLIGHT_FILE_LOCAL
