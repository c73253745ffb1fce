// Parity on the real driver: the vertex stage's outputs, read back by transform feedback, are
// bit-identical to light_vertices (issue 5) for retail-terrain (terrain.vert) and retail-object
// (mesh.vert, mesh_instanced.vert), over >= 100,000 random normals and >= 50 random states (the
// sanitizer build runs a tenth of the states, tests/support/sanitizer_build.hpp).
#include <bit>
#include <cmath>
#include <random>

#include "gpu/gl_test_support.hpp"
#include "support/sanitizer_build.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

std::vector<Vec3> random_normals(std::mt19937& rng, std::size_t n) {
  std::normal_distribution<float> g(0.0f, 1.0f);
  std::uniform_real_distribution<float> u(-1.5f, 1.5f);
  std::vector<Vec3> out;
  out.reserve(n);
  // A few exact cases first: up, down, axes, zero.
  for (Vec3 v : {Vec3{0, 0, 1}, Vec3{0, 0, -1}, Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 0},
                 Vec3{-0.0f, -0.0f, 1.0f}}) {
    out.push_back(v);
  }
  while (out.size() < n) {
    if (out.size() % 8 == 7) {  // some non-unit normals (packed or unnormalised inputs)
      out.push_back(Vec3{u(rng), u(rng), u(rng)});
      continue;
    }
    Vec3 v{g(rng), g(rng), g(rng)};
    const float l = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
    if (l < 1e-6f) continue;
    out.push_back(Vec3{v.x / l, v.y / l, v.z / l});
  }
  return out;
}

LightingState random_state(std::mt19937& rng) {
  std::uniform_real_distribution<float> level(0.0f, 1.2f);
  std::uniform_real_distribution<float> comp(-1.6f, 1.6f);
  std::uniform_int_distribution<int> byte(0, 255);
  LightingState s;
  s.ambient_level = level(rng);
  s.ambient_color =
      Color8{static_cast<std::uint8_t>(byte(rng)), static_cast<std::uint8_t>(byte(rng)),
             static_cast<std::uint8_t>(byte(rng)), 255};
  s.sun = Vec3{comp(rng), comp(rng), comp(rng)};
  s.sun_color = Color8{static_cast<std::uint8_t>(byte(rng)), static_cast<std::uint8_t>(byte(rng)),
                       static_cast<std::uint8_t>(byte(rng)), 255};
  return s;
}

struct Mismatch {
  std::size_t count = 0;
  std::size_t first = 0;
};

void run_parity(GlContext& ctx, ProgramKind kind, LightingModelKind model_kind, int states,
                std::size_t normals_per_state) {
  std::mt19937 rng(20261214u + static_cast<unsigned>(model_kind) * 7u +
                   static_cast<unsigned>(kind));
  const LightingModel model = LightingModel::preset(model_kind);
  const ShaderVariant variant = shader_variant_for(model);
  std::size_t total = 0;
  for (int k = 0; k < states; ++k) {
    const LightingState state = random_state(rng);
    const std::vector<Vec3> normals = random_normals(rng, normals_per_state);
    const FrameLighting frame = make_frame_lighting(state, model);
    const SceneLightingUbo ubo = SceneLightingUbo::from_frame(frame, state, model, FogState{});
    std::vector<Rgb> cpu(normals.size());
    std::vector<Rgba8> cpu8(normals.size());
    light_vertices(frame, std::span<const Vec3>(normals), std::span<Rgb>(cpu));
    light_vertices(frame, std::span<const Vec3>(normals), std::span<Rgba8>(cpu8));
    auto gpu = capture_vertex_lighting(ctx, kind, variant, ubo, normals);
    ASSERT_TRUE(gpu.ok()) << gpu.error().message;
    std::size_t bad = 0;
    for (std::size_t i = 0; i < normals.size(); ++i) {
      const bool same =
          std::bit_cast<std::uint32_t>(gpu->lit[i].r) == std::bit_cast<std::uint32_t>(cpu[i].r) &&
          std::bit_cast<std::uint32_t>(gpu->lit[i].g) == std::bit_cast<std::uint32_t>(cpu[i].g) &&
          std::bit_cast<std::uint32_t>(gpu->lit[i].b) == std::bit_cast<std::uint32_t>(cpu[i].b) &&
          gpu->bytes[i] == cpu8[i];
      if (!same && bad++ < 3) {
        ADD_FAILURE() << program_name(kind) << " state " << k << " normal " << i << " ("
                      << normals[i].x << ", " << normals[i].y << ", " << normals[i].z << "): gpu "
                      << gpu->lit[i].r << " " << gpu->lit[i].g << " " << gpu->lit[i].b << " bytes "
                      << int(gpu->bytes[i].r) << " " << int(gpu->bytes[i].g) << " "
                      << int(gpu->bytes[i].b) << " cpu " << cpu[i].r << " " << cpu[i].g << " "
                      << cpu[i].b << " bytes " << int(cpu8[i].r) << " " << int(cpu8[i].g) << " "
                      << int(cpu8[i].b);
      }
    }
    EXPECT_EQ(bad, 0u) << "state " << k;
    total += normals.size();
  }
  EXPECT_GE(total, static_cast<std::size_t>(states) * normals_per_state);
}

TEST(GlParityTests, RetailTerrainBitIdentical) {
  ACLIGHT_REQUIRE_GL(ctx);
  run_parity(*ctx, ProgramKind::kTerrain, LightingModelKind::kRetailTerrain,
             static_cast<int>(test::sweep_count(50, 10)), 100000);
}

TEST(GlParityTests, RetailObjectBitIdentical) {
  ACLIGHT_REQUIRE_GL(ctx);
  run_parity(*ctx, ProgramKind::kMesh, LightingModelKind::kRetailObject,
             static_cast<int>(test::sweep_count(50, 10)), 100000);
}

TEST(GlParityTests, RetailObjectInstancedBitIdentical) {
  ACLIGHT_REQUIRE_GL(ctx);
  run_parity(*ctx, ProgramKind::kMeshInstanced, LightingModelKind::kRetailObject, 10, 20000);
}

TEST(GlParityTests, OtherPresetsBitIdentical) {
  // The seed and legacy presets share the formula; check them too (fewer states).
  ACLIGHT_REQUIRE_GL(ctx);
  for (LightingModelKind k : {LightingModelKind::kSeed, LightingModelKind::kLegacyTerrain,
                              LightingModelKind::kLegacyMesh, LightingModelKind::kLegacySky}) {
    run_parity(*ctx, ProgramKind::kTerrain, k, 5, 20000);
  }
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

TEST(GlParityTests, ReservedSlotsAreNotRead) {
  // lights[1..7] of SceneLighting are reserved: indoor lights go through the interior program's
  // HardwareLighting block (d3d_lighting.glsl). Filling them must not change the sun-and-ambient
  // result, which stays bit-identical to light_vertex.
  ACLIGHT_REQUIRE_GL(ctx);
  FrameLighting f;
  f.sun = Vec3{0.0f, 0.6f, 0.8f};
  f.sun_rgb = Vec3{0.5f, 0.4f, 0.3f};
  f.ambient_rgb = Vec3{0.1f, 0.1f, 0.1f};
  SceneLightingUbo u = SceneLightingUbo::from_frame(
      f, LightingState{}, LightingModel::preset(LightingModelKind::kRetailObject), FogState{});
  u.cell_ambient.w = 3.0f;  // as if three lights were active
  u.lights[1].dir_and_range = Std140Vec4{0.0f, 0.0f, 2.0f, 0.0f};
  u.lights[1].color_and_intensity = Std140Vec4{0.25f, 0.0f, 0.0f, 2.0f};
  u.lights[2].dir_and_range = Std140Vec4{0.0f, 0.0f, 4.0f, 10.0f};
  u.lights[2].color_and_intensity = Std140Vec4{0.0f, 1.0f, 0.0f, 1.0f};
  const std::vector<Vec3> normals = {Vec3{0, 0, 1}, Vec3{0, 0, -1}, Vec3{1, 0, 0}};
  auto got = capture_vertex_lighting(*ctx, ProgramKind::kMesh, ShaderVariant{}, u, normals);
  ASSERT_TRUE(got.ok()) << got.error().message;
  for (std::size_t i = 0; i < normals.size(); ++i) {
    EXPECT_EQ(got->lit[i], light_vertex(f, normals[i])) << i;
  }
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
