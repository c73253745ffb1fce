// `aclight check` on the synthetic whole-world cell dat (255 x 255 = 65,025 landblocks, block
// size 256, stored plain and zlib-compressed): records per second of check_dat, against a plain
// loop that only reads every record's bytes through the container (DatFile::read_into), timed
// in the same iteration so the ratio compares like with like (docs/check.md "Benchmark").
// Run: build/release/bench/bench_check [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "aclight/dat.hpp"
#include "aclight/dat_check.hpp"
#include "aclight/synthetic.hpp"
#include "bench_world.hpp"

namespace {

const std::string& world_path(bool compressed) {
  return aclight::bench::synthetic_world_path(compressed);
}

// The ratio base: the directory walk and every record's bytes, nothing decoded.
std::size_t read_every_record(const aclight::DatFile& dat) {
  auto entries = dat.entries();
  if (!entries.ok()) std::abort();
  std::vector<std::uint8_t> buf;
  std::size_t bytes = 0;
  for (const auto& e : *entries) {
    if (!dat.read_into(e, buf).ok()) std::abort();
    bytes += buf.size();
  }
  return bytes;
}

std::size_t check_world(const aclight::DatFile& dat, unsigned jobs) {
  aclight::DatCheckOptions o;
  o.jobs = jobs;
  auto report = aclight::check_dat(dat, o);
  if (!report.ok() || !report->ok()) std::abort();
  return report->checked;
}

// Arg 0: compressed; arg 1: threads for check_dat (the read loop is serial).
void BM_CheckWorldVsRead(benchmark::State& state) {
  auto dat = aclight::DatFile::open(world_path(state.range(0) != 0));
  if (!dat.ok()) std::abort();
  const auto jobs = static_cast<unsigned>(state.range(1));
  double read_s = 0, check_s = 0;
  std::size_t records = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(read_every_record(*dat));
    const auto t1 = std::chrono::steady_clock::now();
    records = check_world(*dat, jobs);
    const auto t2 = std::chrono::steady_clock::now();
    read_s += std::chrono::duration<double>(t1 - t0).count();
    check_s += std::chrono::duration<double>(t2 - t1).count();
  }
  const auto n = static_cast<double>(state.iterations());
  state.counters["records"] = static_cast<double>(records);
  state.counters["read_ms"] = 1000.0 * read_s / n;
  state.counters["check_ms"] = 1000.0 * check_s / n;
  state.counters["read_records_per_s"] = static_cast<double>(records) * n / read_s;
  state.counters["check_records_per_s"] = static_cast<double>(records) * n / check_s;
  state.counters["ratio"] = check_s / read_s;
}
BENCHMARK(BM_CheckWorldVsRead)
    ->Args({0, 1})
    ->Args({0, 2})
    ->Args({1, 1})
    ->Args({1, 2})
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
