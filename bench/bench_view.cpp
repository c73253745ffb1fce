// What `aclight view` does for one /frame (docs/view.md): render_frame (tools/aclight, the
// function `render` uses) for the builtin 4 × 4 landscape at 1280 × 720 in perspective, on the
// session's kept GL context and renderer, then the PNG encode the response carries (view_png.cpp).
// Issue 14 asks for a frame served in under 100 ms on the project's 2 cores.
//   build/release/bench/bench_view --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#ifdef ACLIGHT_HAVE_GL
#include <cstdio>

#include "aclight/image.hpp"
#include "aclight/load_region.hpp"
#include "render_frame.hpp"
#include "view_png.hpp"

namespace aclight::cli {

// The CLI's error printers (main.cpp), which moment.cpp refers to.
int fail(const std::string& message) {
  std::fprintf(stderr, "aclight: %s\n", message.c_str());
  return 1;
}
int fail(const Error& error) {
  return fail(error.message);
}

namespace {

FrameParams frame(const char* view, const char* size) {
  FrameParams p;
  p.view = view;
  p.size = size;
  p.moment.t = "0.5";
  return p;
}

// Alternating between two moments, as dragging the slider does (the scene stays uploaded).
void frame_bench(benchmark::State& state, const char* view, const char* size, bool encode) {
  static const Result<Region> region = load_region("builtin");
  static FrameSession session;
  FrameParams p = frame(view, size);
  if (auto warm = render_frame(*region, p, session); !warm) {
    state.SkipWithError(warm.error().message.c_str());
    return;
  }
  int i = 0;
  std::size_t bytes = 0;
  for (auto _ : state) {
    p.moment.t = (i++ & 1) ? "0.25" : "0.5";
    auto image = render_frame(*region, p, session);
    if (!image) {
      state.SkipWithError(image.error().message.c_str());
      return;
    }
    if (encode) {
      auto png = encode_png_fast(*image);
      bytes = png ? png->size() : 0;
      benchmark::DoNotOptimize(png);
    }
    benchmark::DoNotOptimize(image);
  }
  state.counters["png_bytes"] = static_cast<double>(bytes);
}

void BM_ViewFramePerspective720p(benchmark::State& state) {
  frame_bench(state, "perspective", "1280x720", true);
}
void BM_ViewRenderOnlyPerspective720p(benchmark::State& state) {
  frame_bench(state, "perspective", "1280x720", false);
}
void BM_ViewFrameTop720p(benchmark::State& state) {
  frame_bench(state, "top", "1280x720", true);
}
BENCHMARK(BM_ViewFramePerspective720p)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ViewRenderOnlyPerspective720p)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ViewFrameTop720p)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace aclight::cli
#endif

BENCHMARK_MAIN();
