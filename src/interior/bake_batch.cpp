// The bake's batch entry points: size checks, the split over the worker pool (one pool for the
// whole library, src/common/parallel.hpp) and the dispatched SIMD kernel. Every split and
// every target gives bake_static_light_vertex's bytes (docs/interior.md "The static-light bake").
#include <algorithm>
#include <cassert>

#include "aclight/static_light_bake.hpp"
#include "common/parallel.hpp"
#include "interior/bake_detail.hpp"
#include "lighting/light_kernels.hpp"

namespace aclight {

namespace {

using bake_detail::BakeLight;
using detail::ThreadPool;

// Work is counted in vertex·lights (one light evaluated at one vertex). Below this much, one
// thread does the whole batch (waking the pool costs more); above, tasks of about this much
// are handed out dynamically, at least four per thread.
constexpr std::size_t kParallelMinWork = std::size_t{1} << 16;
constexpr std::size_t kTaskWork = std::size_t{1} << 16;

unsigned thread_count(std::size_t work, unsigned requested) {
  if (work < kParallelMinWork || requested == 1) return 1;
  const unsigned pool = ThreadPool::instance().size();
  return requested == 0 ? pool : std::min(requested, pool);
}

void bake_range(const std::vector<BakeLight>& lights, std::span<const Vec3> positions,
                std::span<const Vec3> normals, std::span<Rgba8> out, std::size_t begin,
                std::size_t count) {
  if (lights.empty()) {
    // No light: every channel stays 0 (the accumulators start at 0).
    std::fill(out.begin() + static_cast<std::ptrdiff_t>(begin),
              out.begin() + static_cast<std::ptrdiff_t>(begin + count), Rgba8{0, 0, 0, 255});
    return;
  }
  bake_detail::bake_simd(lights.data(), lights.size(), positions.data() + begin,
                         normals.data() + begin, out.data() + begin, count);
}

}  // namespace

void bake_static_lights(std::span<const Vec3> positions, std::span<const Vec3> normals,
                        std::span<const StaticLight> lights, std::span<Rgba8> out,
                        const BakeOptions& options) {
  assert(positions.size() == out.size() && normals.size() == out.size());
  const std::size_t n = std::min({positions.size(), normals.size(), out.size()});
  const std::vector<BakeLight> prepared = bake_detail::prepare_lights(lights, options);
  const std::size_t per_vertex = std::max<std::size_t>(prepared.size(), 1);
  const unsigned threads = thread_count(n * per_vertex, options.threads);
  if (threads <= 1) {
    bake_range(prepared, positions, normals, out, 0, n);
    return;
  }
  std::size_t per = std::max<std::size_t>(kTaskWork / per_vertex, 64);
  per = std::min(per, (n + 4 * threads - 1) / (4 * threads));
  per = (per + 63) / 64 * 64;
  const auto tasks = static_cast<unsigned>((n + per - 1) / per);
  ThreadPool::instance().run(tasks, threads, [&](unsigned t) {
    const std::size_t begin = per * t;
    bake_range(prepared, positions, normals, out, begin, std::min(per, n - begin));
  });
}

void bake_static_lights(std::span<const BakeMesh> meshes, const BakeOptions& options) {
  // Group consecutive meshes into tasks of about kTaskWork vertex·lights each.
  std::vector<std::size_t> starts;  // first mesh of each task
  std::size_t work = 0, total = 0;
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    const BakeMesh& m = meshes[i];
    assert(m.positions.size() == m.out.size() && m.normals.size() == m.out.size());
    if (i == 0 || work >= kTaskWork) {
      starts.push_back(i);
      work = 0;
    }
    const std::size_t w = m.out.size() * std::max<std::size_t>(m.lights.size(), 1);
    work += w;
    total += w;
  }
  const auto bake_one = [&](const BakeMesh& m) {
    const std::size_t n = std::min({m.positions.size(), m.normals.size(), m.out.size()});
    bake_range(bake_detail::prepare_lights(m.lights, options), m.positions, m.normals, m.out, 0, n);
  };
  const unsigned threads = thread_count(total, options.threads);
  if (threads <= 1 || starts.size() < 2) {
    for (const BakeMesh& m : meshes) bake_one(m);
    return;
  }
  starts.push_back(meshes.size());
  ThreadPool::instance().run(static_cast<unsigned>(starts.size() - 1), threads, [&](unsigned t) {
    for (std::size_t i = starts[t]; i < starts[t + 1]; ++i) bake_one(meshes[i]);
  });
}

std::string_view bake_simd_target() {
  return lighting_kernels::target_name(bake_detail::bake_dispatched_target());
}

}  // namespace aclight
