// `aclight relight-world (CELL.dat | --synthetic) REGION (--time S | --t F) [--threads N]
//  [-o lighting.bin] [--json]`: relights every landblock, times each stage against the memory
// bandwidth bound measured by a copy probe in the same run (docs/relight-world.md).
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "aclight/copy_probe.hpp"
#include "aclight/lighting.hpp"
#include "aclight/load_region.hpp"
#include "aclight/region.hpp"
#include "aclight/sky.hpp"
#include "aclight/world.hpp"
#include "command.hpp"
#include "median.hpp"
#include "moment.hpp"

inline namespace ACLIGHT_FILE_LOCAL {

struct Args {
  std::vector<std::string> positional;
  bool synthetic = false;
  bool lenient = false;
  aclight::cli::MomentArgs moment;
  unsigned threads = 0;
  std::string output;
  std::string model = "retail-terrain";
  unsigned seed = 1;
  int size = 255;
  int probe_mib = 256;
  int repeats = 5;
  bool json = false;
  std::string lod = "full";
  std::string viewer;  // 0xXXYY, with --lod retail
};

using aclight::cli::median;

// One line redrawn in place on stderr: stage, count, rate, ETA.
class ProgressBar {
 public:
  explicit ProgressBar(bool enabled) : enabled_(enabled) {}
  void update(std::string_view stage, std::size_t done, std::size_t total) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    if (stage != stage_) {
      stage_ = std::string(stage);
      start_ = now;
    }
    const double s = std::chrono::duration<double>(now - start_).count();
    const double rate = s > 0.0 ? static_cast<double>(done) / s : 0.0;
    const double eta = rate > 0.0 ? static_cast<double>(total - done) / rate : 0.0;
    const int width = 30;
    const int filled = total ? static_cast<int>(width * static_cast<double>(done) / total) : width;
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(width, '.');
    std::fprintf(stderr, "\r\x1b[K%-9s [%s] %zu/%zu blocks  %.0f blocks/s  ETA %.1f s",
                 stage_.c_str(), bar.c_str(), done, total, rate, eta);
    if (done == total) std::fputc('\n', stderr);
    std::fflush(stderr);
  }

 private:
  bool enabled_;
  std::string stage_;
  std::chrono::steady_clock::time_point start_;
};

int run(const Args& args) {
  using aclight::cli::fail;
  const std::size_t want = args.synthetic ? 1 : 2;
  if (args.positional.size() != want) {
    std::cerr << "aclight: relight-world takes "
              << (args.synthetic ? "REGION with --synthetic" : "CELL.dat REGION") << "\n";
    return 2;
  }
  const std::string& region_arg = args.positional.back();
  auto moment = aclight::cli::to_moment(args.moment);
  if (!moment) return aclight::cli::fail_usage(moment.error());
  auto region = aclight::load_region(region_arg, aclight::RegionJsonOptions{args.lenient});
  if (!region) return fail(region.error());
  auto snapshot = aclight::snapshot_at(*region, *moment);
  if (!snapshot) return fail(snapshot.error());
  auto model = aclight::LightingModel::from_name(args.model);
  if (!model) return aclight::cli::fail_usage("--model: unknown model '" + args.model + "'");

  if (args.lod != "full" && args.lod != "retail")
    return aclight::cli::fail_usage("--lod: retail or full, got \"" + args.lod + "\"");
  int viewer_x = 0, viewer_y = 0;
  if (args.lod == "retail") {
    char* end = nullptr;
    const unsigned long v = std::strtoul(args.viewer.c_str(), &end, 16);
    if (args.viewer.empty() || *end != '\0' || v > 0xFFFF || (v >> 8) > 254 || (v & 0xFF) > 254)
      return aclight::cli::fail_usage("--lod retail needs --viewer 0xXXYY (the viewer's block)");
    viewer_x = static_cast<int>(v >> 8);
    viewer_y = static_cast<int>(v & 0xFF);
  } else if (!args.viewer.empty()) {
    return aclight::cli::fail_usage("--viewer goes with --lod retail");
  }

  aclight::WorldSource source;
  source.synthetic = args.synthetic;
  source.seed = args.seed;
  source.blocks_x = args.size;
  source.blocks_y = args.size;
  if (!args.synthetic) source.cell_dat = args.positional.front();
  const bool tty = isatty(STDERR_FILENO) && isatty(STDOUT_FILENO) && !args.json;
  ProgressBar bar(tty);
  aclight::RelightWorldOptions options;
  options.threads = args.threads;
  options.model = *model;
  options.extra_relight_passes = args.repeats;
  options.lod_retail = args.lod == "retail";
  options.viewer_block_x = viewer_x;
  options.viewer_block_y = viewer_y;
  options.progress = [&bar](std::string_view s, std::size_t d, std::size_t t) {
    bar.update(s, d, t);
  };
  const unsigned threads =
      args.threads ? args.threads : std::max(1u, std::thread::hardware_concurrency());

  auto world = aclight::relight_world(source, *region, *snapshot, options);
  if (!world) return fail(world.error());
  // The probe runs in the same process with the same thread count, so the bound is this
  // machine in this run (after the relight, so that bad input fails fast).
  const double bandwidth =
      aclight::measure_copy_bandwidth(static_cast<std::size_t>(args.probe_mib) << 20, threads);
  std::uint64_t written = 0;
  if (!args.output.empty()) {
    const auto start = std::chrono::steady_clock::now();
    auto w = aclight::write_world_lighting(args.output, *world);
    if (!w) return fail(w.error());
    written = *w;
    world->stages.push_back(
        {"write", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
         2 * written});  // bytes gathered in memory + bytes written out
  }

  const std::size_t blocks = world->block_ids.size();
  const std::size_t vertices = world->colors.size();
  double total_s = 0.0;
  std::uint64_t total_bytes = 0;
  for (const auto& st : world->stages) {
    total_s += st.seconds;
    total_bytes += st.bytes;
  }
  auto bound = [&](std::uint64_t bytes) { return static_cast<double>(bytes) / bandwidth; };
  // One light tick: the median of the passes after the first (the first alone with --repeats 0).
  const std::vector<double>& passes = world->relight_passes;
  const double tick_s = passes.size() > 1
                            ? median(std::vector<double>(passes.begin() + 1, passes.end()))
                            : passes.front();
  std::uint64_t tick_bytes = 0;  // a tick moves what the relight stage does
  for (const auto& st : world->stages) {
    if (st.name == "relight") tick_bytes = st.bytes;
  }

  if (args.json) {
    nlohmann::json j;
    j["source"] = args.synthetic ? std::string("synthetic") : args.positional.front();
    j["region"] = region_arg;
    j["blocks"] = blocks;
    j["vertices"] = vertices;
    j["threads"] = threads;
    j["t"] = world->t;
    j["day_group"] = world->day_group;
    j["model"] = std::string(model->name());
    j["lod"] = args.lod;
    if (args.lod == "retail") {
      char vb[8];
      std::snprintf(vb, sizeof vb, "0x%02X%02X", viewer_x, viewer_y);
      j["viewer_block"] = vb;
    }
    j["bandwidth_bytes_per_second"] = bandwidth;
    j["probe_bytes"] = 2 * (static_cast<std::uint64_t>(args.probe_mib) << 20);
    nlohmann::json stages = nlohmann::json::array();
    for (const auto& st : world->stages) {
      stages.push_back({{"name", st.name},
                        {"seconds", st.seconds},
                        {"bytes", st.bytes},
                        {"bound_seconds", bound(st.bytes)},
                        {"ratio_to_bound", st.seconds / bound(st.bytes)}});
    }
    j["stages"] = stages;
    j["total"] = {{"seconds", total_s},
                  {"bytes", total_bytes},
                  {"bound_seconds", bound(total_bytes)},
                  {"ratio_to_bound", total_s / bound(total_bytes)}};
    j["relight_passes"] = passes;
    j["relight_tick"] = {{"repeats", passes.size() - 1},
                         {"median_seconds", tick_s},
                         {"bytes", tick_bytes},
                         {"bound_seconds", bound(tick_bytes)},
                         {"ratio_to_bound", tick_s / bound(tick_bytes)}};
    j["relight_vertices_per_second"] = tick_s > 0 ? vertices / tick_s : 0.0;
    j["output"] = args.output.empty() ? nlohmann::json(nullptr) : nlohmann::json(args.output);
    j["output_bytes"] = written;
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::printf(
      "relight-world: %zu blocks, %zu vertices, %u threads, t %.4f, day group %d (%s), %s\n",
      blocks, vertices, threads, static_cast<double>(world->t), world->day_group,
      snapshot->day_group_name.c_str(), std::string(model->name()).c_str());
  std::printf("copy bandwidth %.2f GB/s (read + write, %d MiB probe)\n", bandwidth / 1e9,
              args.probe_mib);
  std::printf("%-9s %10s %10s %10s %8s\n", "stage", "seconds", "MB", "bound s", "x bound");
  for (const auto& st : world->stages) {
    std::printf("%-9s %10.4f %10.1f %10.4f %8.2f\n", st.name.c_str(), st.seconds, st.bytes / 1e6,
                bound(st.bytes), st.seconds / bound(st.bytes));
  }
  std::printf("%-9s %10.4f %10.1f %10.4f %8.2f\n", "total", total_s, total_bytes / 1e6,
              bound(total_bytes), total_s / bound(total_bytes));
  std::printf(
      "relight tick (median of %zu passes after the first): %.4f s, %.2f x bound, %.1f M "
      "vertices/s\n",
      passes.size() - 1, tick_s, tick_s / bound(tick_bytes),
      tick_s > 0 ? vertices / tick_s / 1e6 : 0.0);
  if (!args.output.empty())
    std::fprintf(stderr, "wrote %s (%llu bytes)\n", args.output.c_str(),
                 static_cast<unsigned long long>(written));
  return 0;
}

aclight::cli::CommandRegistrar reg{
    "relight-world",
    "relights every landblock of a cell dat (or a synthetic world) with progress and timing",
    [](CLI::App& app) {
      auto args = std::make_shared<Args>();
      app.add_option("CELL_DAT_REGION", args->positional,
                     "CELL.dat REGION, or only REGION with --synthetic")
          ->required();
      aclight::cli::add_lenient_flag(app, args->lenient);
      app.add_flag("--synthetic", args->synthetic,
                   "the synthetic 255x255 world instead of a cell dat");
      aclight::cli::add_moment_options(app, args->moment);
      app.add_option("--threads", args->threads, "worker threads (default: every hardware thread)");
      app.add_option("-o,--output", args->output,
                     "write the per-vertex colours (docs/relight-world.md)");
      app.add_option("--model", args->model, "lighting model (default retail-terrain)");
      app.add_option("--seed", args->seed, "synthetic world seed (default 1)");
      app.add_option("--size", args->size, "synthetic world: N x N blocks (default 255)")
          ->check(CLI::Range(1, 255));
      app.add_option("--probe-mib", args->probe_mib, "copy probe buffer size in MiB (default 256)")
          ->check(CLI::Range(1, 4096));
      app.add_option("--repeats", args->repeats,
                     "relight passes after the first, timed as light ticks (default 5)")
          ->check(CLI::Range(0, 1000));
      app.add_flag("--json", args->json, "print one JSON object");
      app.add_option("--lod", args->lod,
                     "full (every block at full resolution) or retail (the LOD rings around "
                     "--viewer)")
          ->capture_default_str();
      app.add_option("--viewer", args->viewer, "the viewer's block 0xXXYY (with --lod retail)");
      return aclight::cli::Runner{[args] { return run(*args); }};
    }};

}  // namespace ACLIGHT_FILE_LOCAL
