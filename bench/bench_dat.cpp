// The whole-world cell dat (255 x 255 = 65,025 synthetic landblocks, block size 256): time to
// open it and decode every landblock, as a ratio to reading the same file's bytes, in the same
// run (BM_WorldDecodeVsRead reports `ratio`). Run: build/release/bench/bench_dat
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "aclight/dat.hpp"
#include "aclight/landblock.hpp"
#include "aclight/synthetic.hpp"
#include "bench_world.hpp"

namespace {

const std::string& world_path(bool compressed) {
  return aclight::bench::synthetic_world_path(compressed);
}

// Reads the whole file with stdio into a buffer kept between runs.
std::size_t read_bytes(const std::string& path, std::vector<char>& buf) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) std::abort();
  std::fseek(f, 0, SEEK_END);
  auto n = static_cast<std::size_t>(std::ftell(f));
  std::fseek(f, 0, SEEK_SET);
  buf.resize(n);
  if (std::fread(buf.data(), 1, n, f) != n) std::abort();
  std::fclose(f);
  return n;
}

// Opens the dat, walks the directory and decodes every landblock; returns a checksum.
std::uint64_t decode_world(const std::string& path) {
  auto dat = aclight::DatFile::open(path);
  if (!dat.ok()) std::abort();
  auto entries = dat->entries();
  if (!entries.ok()) std::abort();
  std::vector<std::uint8_t> buf;
  std::uint64_t sum = 0;
  for (const auto& e : *entries) {
    if (!dat->read_into(e, buf).ok()) std::abort();
    auto lb = aclight::decode_landblock(buf);
    if (!lb.ok()) std::abort();
    sum += lb->height[40];
  }
  return sum;
}

void BM_ReadWorldBytes(benchmark::State& state) {
  const std::string& path = world_path(state.range(0) != 0);
  std::vector<char> buf;
  for (auto _ : state) benchmark::DoNotOptimize(read_bytes(path, buf));
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) *
                          static_cast<int64_t>(buf.size()));
}
BENCHMARK(BM_ReadWorldBytes)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_OpenAndDecodeWorld(benchmark::State& state) {
  const std::string& path = world_path(state.range(0) != 0);
  for (auto _ : state) benchmark::DoNotOptimize(decode_world(path));
  state.counters["landblocks"] = 65025;
}
BENCHMARK(BM_OpenAndDecodeWorld)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// Both timings in every iteration, so the ratio compares like with like (same cache state).
void BM_WorldDecodeVsRead(benchmark::State& state) {
  const std::string& path = world_path(state.range(0) != 0);
  std::vector<char> buf;
  double read_s = 0, decode_s = 0;
  for (auto _ : state) {
    auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(read_bytes(path, buf));
    auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(decode_world(path));
    auto t2 = std::chrono::steady_clock::now();
    read_s += std::chrono::duration<double>(t1 - t0).count();
    decode_s += std::chrono::duration<double>(t2 - t1).count();
  }
  auto n = static_cast<double>(state.iterations());
  state.counters["read_ms"] = 1000.0 * read_s / n;
  state.counters["decode_ms"] = 1000.0 * decode_s / n;
  state.counters["ratio"] = decode_s / read_s;
}
BENCHMARK(BM_WorldDecodeVsRead)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
