// The bake's batch paths are the scalar reference bit for bit: every compiled SIMD target,
// every tail length, any thread count, one mesh or many, with random and edge-case inputs
// (light on the vertex, dist² = 1, the range edge, NaN and infinite values).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "aclight/static_light_bake.hpp"
#include "interior/bake_detail.hpp"
#include "lighting/light_kernels.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

struct Mesh {
  std::vector<Vec3> positions, normals;
};

Mesh random_mesh(std::mt19937& rng, std::size_t n) {
  std::uniform_real_distribution<float> pos(-12.0f, 12.0f);
  std::normal_distribution<float> g(0.0f, 1.0f);
  Mesh m;
  for (std::size_t i = 0; i < n; ++i) {
    m.positions.push_back(Vec3{pos(rng), pos(rng), pos(rng)});
    Vec3 v{g(rng), g(rng), g(rng)};
    const float l = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
    if (i % 7 != 3 && l > 1e-6f) v = Vec3{v.x / l, v.y / l, v.z / l};  // some non-unit normals
    m.normals.push_back(v);
  }
  return m;
}

std::vector<StaticLight> random_lights(std::mt19937& rng, int count) {
  std::uniform_real_distribution<float> pos(-12.0f, 12.0f);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  std::uniform_real_distribution<float> fall(0.5f, 15.0f);
  std::uniform_int_distribution<int> type(0, 9);
  std::vector<StaticLight> out;
  for (int i = 0; i < count; ++i) {
    StaticLight l;
    const int t = type(rng);
    l.type = t < 7 ? LightType::kPoint : (t < 9 ? LightType::kDirectional : LightType::kSpot);
    l.position = Vec3{pos(rng), pos(rng), pos(rng)};
    l.direction = Vec3{unit(rng) - 0.5f, unit(rng) - 0.5f, unit(rng) - 0.5f};
    l.color = Vec3{unit(rng), unit(rng), unit(rng)};
    l.intensity = 3.0f * unit(rng);
    l.falloff = fall(rng);
    out.push_back(l);
  }
  return out;
}

// Vertices that hit the special cases for the lights of `lights`: on a light, at distance
// exactly 1 and 0.5, on the range edge, beyond it, and NaN / infinite components.
void add_edge_cases(Mesh& m, const std::vector<StaticLight>& lights) {
  const float inf = std::numeric_limits<float>::infinity();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (const StaticLight& l : lights) {
    if (l.type != LightType::kPoint) continue;
    const Vec3 p = l.position;
    const float range = static_cast<float>(static_cast<double>(l.falloff) * 1.3);
    for (float dz : {0.0f, 1.0f, 0.5f, -1.0f, range, -range, std::nextafter(range, 0.0f)}) {
      m.positions.push_back(Vec3{p.x, p.y, p.z - dz});
      m.normals.push_back(Vec3{0, 0, 1});
    }
  }
  m.positions.push_back(Vec3{nan, 0, 0});
  m.normals.push_back(Vec3{0, 0, 1});
  m.positions.push_back(Vec3{0, 0, 0});
  m.normals.push_back(Vec3{nan, 0, 1});
  m.positions.push_back(Vec3{inf, 0, 0});
  m.normals.push_back(Vec3{0, 0, 1});
  m.positions.push_back(Vec3{0, 0, 0});
  m.normals.push_back(Vec3{0, 0, 0});
  m.positions.push_back(Vec3{0, 0, 0});
  m.normals.push_back(Vec3{3e38f, 3e38f, 0});
}

std::vector<Rgba8> reference(const Mesh& m, const std::vector<StaticLight>& lights,
                             const BakeOptions& o = {}) {
  std::vector<Rgba8> out(m.positions.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i] = bake_static_light_vertex(m.positions[i], m.normals[i], lights, o);
  }
  return out;
}

std::size_t mismatches(const std::vector<Rgba8>& a, const std::vector<Rgba8>& b) {
  std::size_t bad = 0;
  for (std::size_t i = 0; i < a.size(); ++i) bad += a[i] == b[i] ? 0 : 1;
  return bad;
}

class TargetGuard {
 public:
  ~TargetGuard() { lighting_kernels::set_targets_for_test(0); }
};

TEST(BakeBatch, EveryTargetMatchesTheReference) {
  TargetGuard guard;
  std::mt19937 rng(20261215u);
  const std::vector<std::int64_t> targets = lighting_kernels::compiled_targets();
  ASSERT_FALSE(targets.empty());
  std::size_t lit = 0, total = 0;
  std::string names;
  for (std::int64_t t : targets) {
    lighting_kernels::set_targets_for_test(t);
    ASSERT_EQ(bake_detail::bake_dispatched_target(), t) << lighting_kernels::target_name(t);
    for (int round = 0; round < 6; ++round) {
      const std::vector<StaticLight> lights = random_lights(rng, 1 + round * 3);
      Mesh m = random_mesh(rng, 3000);
      add_edge_cases(m, lights);
      const std::vector<Rgba8> want = reference(m, lights);
      std::vector<Rgba8> got(want.size());
      bake_static_lights(m.positions, m.normals, lights, got, BakeOptions{1.3, 1});
      EXPECT_EQ(mismatches(want, got), 0u) << lighting_kernels::target_name(t) << " " << round;
      for (const Rgba8& c : want) lit += (c.r | c.g | c.b) != 0 ? 1 : 0;
      total += want.size();
    }
    names += std::string(lighting_kernels::target_name(t)) + " ";
  }
  // The lighting must vary, or the comparison proves little.
  EXPECT_GT(lit, total / 4);
  std::printf("bake targets checked: %s\n", names.c_str());
}

TEST(BakeBatch, EveryTailLength) {
  TargetGuard guard;
  std::mt19937 rng(7u);
  const std::vector<StaticLight> lights = random_lights(rng, 5);
  for (std::int64_t t : lighting_kernels::compiled_targets()) {
    lighting_kernels::set_targets_for_test(t);
    for (std::size_t n = 0; n < 40; ++n) {
      const Mesh m = random_mesh(rng, n);
      const std::vector<Rgba8> want = reference(m, lights);
      std::vector<Rgba8> got(want.size());
      for (Rgba8& c : got) c = Rgba8{1, 2, 3, 4};  // overwritten by the bake
      bake_static_lights(m.positions, m.normals, lights, got, BakeOptions{1.3, 1});
      EXPECT_EQ(mismatches(want, got), 0u) << lighting_kernels::target_name(t) << " n=" << n;
    }
  }
}

TEST(BakeBatch, ThreadCountsAndManyMeshesGiveTheSameBytes) {
  std::mt19937 rng(99u);
  const std::vector<StaticLight> lights = random_lights(rng, 8);
  const Mesh m = random_mesh(rng, 200000);
  const std::vector<Rgba8> want = reference(m, lights);
  for (unsigned threads : {0u, 1u, 2u, 3u}) {
    std::vector<Rgba8> got(want.size());
    bake_static_lights(m.positions, m.normals, lights, got, BakeOptions{1.3, threads});
    EXPECT_EQ(mismatches(want, got), 0u) << threads;
  }
  // The same vertices cut into meshes of 0 to 400 vertices, each with its own lights.
  struct Cut {
    std::size_t at, n;
    std::vector<StaticLight> lights;
  };
  std::vector<Cut> cuts;
  std::uniform_int_distribution<std::size_t> size(0, 400);
  for (std::size_t at = 0; at < want.size();) {
    const std::size_t n = std::min(size(rng), want.size() - at);
    cuts.push_back(Cut{at, n, random_lights(rng, static_cast<int>(cuts.size() % 11))});
    at += n;
  }
  std::vector<Rgba8> got(want.size()), want_many(want.size());
  std::vector<BakeMesh> meshes;
  for (const Cut& c : cuts) {
    for (std::size_t i = c.at; i < c.at + c.n; ++i) {
      want_many[i] = bake_static_light_vertex(m.positions[i], m.normals[i], c.lights);
    }
    meshes.push_back(BakeMesh{std::span<const Vec3>(m.positions).subspan(c.at, c.n),
                              std::span<const Vec3>(m.normals).subspan(c.at, c.n), c.lights,
                              std::span<Rgba8>(got).subspan(c.at, c.n)});
  }
  EXPECT_GT(meshes.size(), 500u);
  bake_static_lights(meshes);
  EXPECT_EQ(mismatches(want_many, got), 0u);
}

TEST(BakeBatch, ScalarLoopIsTheReference) {
  std::mt19937 rng(5u);
  const std::vector<StaticLight> lights = random_lights(rng, 8);
  Mesh m = random_mesh(rng, 5000);
  add_edge_cases(m, lights);
  const std::vector<Rgba8> want = reference(m, lights);
  std::vector<Rgba8> got(want.size());
  bake_static_lights_scalar(m.positions, m.normals, lights, got);
  EXPECT_EQ(mismatches(want, got), 0u);
  EXPECT_FALSE(bake_simd_target().empty());
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
