// Sky evaluation cost (issue 4): one snapshot evaluation, i.e. snapshot_at on the builtin region
// (calendar, day group, bracket, lighting, fog, sky objects) and its parts, plus one SkyClock
// frame. Ratios between these come from the same run; no absolute thresholds in tests.
#include <benchmark/benchmark.h>

#include "aclight/calendar.hpp"
#include "aclight/load_region.hpp"
#include "aclight/sky.hpp"

namespace {

using namespace aclight;

void BM_SnapshotAtDayFraction(benchmark::State& state) {
  const Region& region = builtin_region();
  Moment m;
  m.group = 0;
  float t = 0.0f;
  for (auto _ : state) {
    m.t = t;
    Result<AtmosphereSnapshot> s = snapshot_at(region, m);
    benchmark::DoNotOptimize(s);
    t += 0.000123f;
    if (t > 1.0f) t -= 1.0f;
  }
}
BENCHMARK(BM_SnapshotAtDayFraction);

void BM_SnapshotAtServerTime(benchmark::State& state) {
  const Region& region = builtin_region();
  Moment m;
  double now = 1.0e9;
  for (auto _ : state) {
    m.server_seconds = now;
    Result<AtmosphereSnapshot> s = snapshot_at(region, m);
    benchmark::DoNotOptimize(s);
    now += 1.7;
  }
}
BENCHMARK(BM_SnapshotAtServerTime);

void BM_CalendarAt(benchmark::State& state) {
  const GameTime& gt = builtin_region().game_time;
  double now = 1.0e9;
  for (auto _ : state) {
    benchmark::DoNotOptimize(calendar_at(gt, now));
    now += 1.7;
  }
}
BENCHMARK(BM_CalendarAt);

void BM_InterpolateLighting(benchmark::State& state) {
  const DayGroup& g = builtin_region().sky->day_groups[0];
  float t = 0.0f;
  for (auto _ : state) {
    benchmark::DoNotOptimize(interpolate_lighting(g, t));
    t += 0.000123f;
    if (t > 1.0f) t -= 1.0f;
  }
}
BENCHMARK(BM_InterpolateLighting);

void BM_SkyObjects(benchmark::State& state) {
  const DayGroup& g = builtin_region().sky->day_groups[0];
  float t = 0.0f;
  for (auto _ : state) {
    benchmark::DoNotOptimize(sky_objects(g, t));
    t += 0.000123f;
    if (t > 1.0f) t -= 1.0f;
  }
}
BENCHMARK(BM_SkyObjects);

void BM_SkyClockFrame(benchmark::State& state) {
  SkyClock clock;
  (void)clock.set_region(builtin_region());
  double now = 1.0e9;
  for (auto _ : state) {
    benchmark::DoNotOptimize(clock.advance(now).relit);
    now += 1.0 / 60.0;  // one frame at 60 Hz; ticks every 3 s, relights every ~21 s
  }
}
BENCHMARK(BM_SkyClockFrame);

}  // namespace

BENCHMARK_MAIN();
