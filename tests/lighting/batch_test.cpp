// light_vertices: every layout, every output, every compiled SIMD target, one and many threads,
// streaming and plain stores, aligned and unaligned spans, tails of every length: all
// bit-identical to light_vertex / to_rgba8 (the definition). Millions of random normals and
// random frames.
#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <limits>
#include <random>
#include <thread>
#include <vector>

#include "aclight/lighting.hpp"
#include "lighting/light_kernels.hpp"
#include "support/sanitizer_build.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

namespace k = lighting_kernels;

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : gen_(seed) {}
  float uniform(float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(gen_); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(gen_()); }
  std::uint8_t byte() { return static_cast<std::uint8_t>(gen_()); }
  std::size_t below(std::size_t n) { return static_cast<std::size_t>(gen_() % n); }
  Vec3 normal() {
    // Mostly unit normals (terrain), some longer or shorter, a few exact special values.
    switch (below(64)) {
      case 0:
        return Vec3{0.0f, 0.0f, 1.0f};
      case 3:
        return Vec3{std::numeric_limits<float>::quiet_NaN(), 0.5f, 0.5f};
      case 4:
        return Vec3{0.0f, std::numeric_limits<float>::infinity(), 1.0f};
      case 5:
        return Vec3{-std::numeric_limits<float>::infinity(), 0.0f, 0.0f};
      case 1:
        return Vec3{-0.0f, 0.0f, -0.0f};
      case 2:
        return Vec3{uniform(-1.5f, 1.5f), uniform(-1.5f, 1.5f), uniform(-1.5f, 1.5f)};
      default: {
        Vec3 v{uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)};
        const float len = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
        if (len < 1e-3f) return Vec3{0.0f, 0.0f, 1.0f};
        return Vec3{v.x / len, v.y / len, v.z / len};
      }
    }
  }
  FrameLighting frame() {
    if (below(4) == 0) {
      // Arbitrary constants, floors and ceilings (including no ceiling).
      FrameLighting f;
      f.sun = Vec3{uniform(-2, 2), uniform(-2, 2), uniform(-2, 2)};
      f.sun_rgb = Vec3{uniform(0, 2), uniform(0, 2), uniform(0, 2)};
      f.ambient_rgb = Vec3{uniform(0, 1), uniform(0, 1), uniform(0, 1)};
      f.ndotl_floor = below(2) ? 0.0f : uniform(-0.5f, 0.5f);
      f.ceiling =
          below(2) ? 1.0f : (below(2) ? std::numeric_limits<float>::infinity() : uniform(0, 2));
      return f;
    }
    LightingState s;
    s.ambient_level = uniform(0.0f, 1.2f);
    s.ambient_color = Color8{byte(), byte(), byte(), 255};
    s.sun_color = Color8{byte(), byte(), byte(), 255};
    const float len = uniform(0.0f, 1.6f);
    const Vec3 dir = normal();
    s.sun = Vec3{dir.x * len, dir.y * len, dir.z * len};
    LightingModel m = LightingModel::preset(static_cast<LightingModelKind>(below(6)));
    m.red_only_ambient = below(2) == 0;
    m.enclosed_cell = below(4) == 0;
    return make_frame_lighting(s, m);
  }

 private:
  std::mt19937_64 gen_;
};

std::uint32_t bits_of(float f) {
  return std::bit_cast<std::uint32_t>(f);
}

// Compares bit patterns (so -0 vs +0 counts as a difference).
::testing::AssertionResult same_rgb(std::span<const Rgb> got, std::span<const Rgb> want) {
  if (got.size() != want.size()) return ::testing::AssertionFailure() << "size";
  for (std::size_t i = 0; i < got.size(); ++i) {
    if (bits_of(got[i].r) != bits_of(want[i].r) || bits_of(got[i].g) != bits_of(want[i].g) ||
        bits_of(got[i].b) != bits_of(want[i].b)) {
      return ::testing::AssertionFailure()
             << "vertex " << i << " of " << got.size() << ": got (" << got[i].r << ", " << got[i].g
             << ", " << got[i].b << ") want (" << want[i].r << ", " << want[i].g << ", "
             << want[i].b << ")";
    }
  }
  return ::testing::AssertionSuccess();
}
::testing::AssertionResult same_rgba8(std::span<const Rgba8> got, std::span<const Rgba8> want) {
  if (got.size() != want.size()) return ::testing::AssertionFailure() << "size";
  for (std::size_t i = 0; i < got.size(); ++i) {
    if (!(got[i] == want[i])) {
      return ::testing::AssertionFailure()
             << "vertex " << i << " of " << got.size() << ": got (" << int{got[i].r} << ", "
             << int{got[i].g} << ", " << int{got[i].b} << ", " << int{got[i].a} << ") want ("
             << int{want[i].r} << ", " << int{want[i].g} << ", " << int{want[i].b} << ")";
    }
  }
  return ::testing::AssertionSuccess();
}

// Runs every batch entry point on [offset, offset + n) of the buffers and compares with the
// scalar reference. Offsets make the spans start unaligned.
struct Buffers {
  std::vector<Vec3> aos;
  std::vector<float> x, y, z;
  std::vector<std::uint32_t> packed;
  std::vector<Rgb> rgb, want_rgb;
  std::vector<Rgba8> rgba, want_rgba;
  void fill(Rng& rng, std::size_t n) {
    aos.resize(n);
    x.resize(n);
    y.resize(n);
    z.resize(n);
    packed.resize(n);
    rgb.assign(n, Rgb{-1, -1, -1});
    want_rgb.resize(n);
    rgba.assign(n, Rgba8{1, 2, 3, 4});
    want_rgba.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      aos[i] = rng.normal();
      x[i] = aos[i].x;
      y[i] = aos[i].y;
      z[i] = aos[i].z;
      packed[i] = rng.u32();  // every bit pattern, byte 3 included (ignored)
    }
  }
};

void check_all(const FrameLighting& f, Buffers& b, std::size_t offset, std::size_t n,
               BatchOptions opt, const std::string& where) {
  SCOPED_TRACE(where + " n=" + std::to_string(n) + " offset=" + std::to_string(offset));
  const auto aos = std::span<const Vec3>(b.aos).subspan(offset, n);
  const NormalsSoA soa{std::span<const float>(b.x).subspan(offset, n),
                       std::span<const float>(b.y).subspan(offset, n),
                       std::span<const float>(b.z).subspan(offset, n)};
  const auto packed = std::span<const std::uint32_t>(b.packed).subspan(offset, n);
  const auto rgb = std::span<Rgb>(b.rgb).subspan(offset, n);
  const auto rgba = std::span<Rgba8>(b.rgba).subspan(offset, n);
  const auto want_rgb = std::span<Rgb>(b.want_rgb).subspan(offset, n);
  const auto want_rgba = std::span<Rgba8>(b.want_rgba).subspan(offset, n);

  for (std::size_t i = 0; i < n; ++i) {
    want_rgb[i] = light_vertex(f, aos[i]);
    want_rgba[i] = to_rgba8(want_rgb[i]);
  }
  light_vertices(f, aos, rgb, opt);
  EXPECT_TRUE(same_rgb(rgb, want_rgb)) << "AoS → RGB";
  light_vertices(f, soa, rgb, opt);
  EXPECT_TRUE(same_rgb(rgb, want_rgb)) << "SoA → RGB";
  light_vertices(f, aos, rgba, opt);
  EXPECT_TRUE(same_rgba8(rgba, want_rgba)) << "AoS → RGBA8";
  light_vertices(f, soa, rgba, opt);
  EXPECT_TRUE(same_rgba8(rgba, want_rgba)) << "SoA → RGBA8";

  for (std::size_t i = 0; i < n; ++i) {
    want_rgb[i] = light_vertex(f, unpack_normal(packed[i]));
    want_rgba[i] = to_rgba8(want_rgb[i]);
  }
  light_vertices_packed(f, packed, rgb, opt);
  EXPECT_TRUE(same_rgb(rgb, want_rgb)) << "packed → RGB";
  light_vertices_packed(f, packed, rgba, opt);
  EXPECT_TRUE(same_rgba8(rgba, want_rgba)) << "packed → RGBA8";
}

class BatchPerTarget : public ::testing::Test {
 protected:
  void TearDown() override { k::set_targets_for_test(0); }
  template <class Fn>
  void for_each_target(Fn fn) {
    k::set_targets_for_test(0);
    const std::vector<std::int64_t> targets = k::compiled_targets();
    ASSERT_FALSE(targets.empty());
    for (const std::int64_t t : targets) {
      k::set_targets_for_test(t);
      ASSERT_EQ(k::dispatched_target(), t) << "dispatch did not switch to " << k::target_name(t);
      SCOPED_TRACE(std::string("target ") + k::target_name(t));
      fn(std::string(k::target_name(t)));
      if (::testing::Test::HasFailure()) return;
    }
    k::set_targets_for_test(0);
  }
};

TEST_F(BatchPerTarget, CompiledTargetsIncludeTheBaseline) {
  const auto targets = k::compiled_targets();
  // Highway always compiles a baseline target (EMU128/SSE2-level on plain x86-64) that runs on
  // any x86-64; on this CPU, AVX2 and AVX-512 targets should be there as well where supported.
  EXPECT_GE(targets.size(), 1u);
  for (auto t : targets) std::printf("  compiled+supported target: %s\n", k::target_name(t));
  EXPECT_FALSE(lighting_simd_target().empty());
}

// Every tail length 0 .. 3·(widest vector) + 1, at several misalignments.
TEST_F(BatchPerTarget, EveryTailLengthAndOffset) {
  Rng rng(1);
  Buffers b;
  b.fill(rng, 256);
  for_each_target([&](const std::string& t) {
    for (std::size_t n = 0; n <= 49; ++n) {
      for (std::size_t offset : {0u, 1u, 3u, 7u}) {
        check_all(rng.frame(), b, offset, n, {}, t);
        check_all(rng.frame(), b, offset, n, {.stores = BatchOptions::Stores::kStreaming}, t);
      }
    }
  });
}

// The 81-vertex landblock (9×9, CLandBlockStruct::calc_lighting, docs/lighting.md
// "retail-terrain"), many random frames.
TEST_F(BatchPerTarget, Landblocks) {
  Rng rng(2);
  Buffers b;
  b.fill(rng, 81 * 64 + 5);
  for_each_target([&](const std::string& t) {
    for (std::size_t blk = 0; blk < 64; ++blk) check_all(rng.frame(), b, blk * 81, 81, {}, t);
    check_all(rng.frame(), b, 5, 81 * 64, {}, t);
  });
}

// About a million random normals per target per path, in random batch sizes and frames.
TEST_F(BatchPerTarget, MillionRandomNormals) {
  Rng rng(3);
  Buffers b;
  b.fill(rng, 20000);
  for_each_target([&](const std::string& t) {
    std::size_t total = 0;
    while (total < 1000000) {
      const std::size_t n = 1 + rng.below(12000);
      const std::size_t offset = rng.below(20000 - n);
      check_all(rng.frame(), b, offset, n, {.threads = 1}, t);
      total += n;
    }
  });
}

// Large batches: the worker pool and, for RGBA8, streaming stores with a misaligned head.
TEST_F(BatchPerTarget, LargeBatchesThreadedAndStreamed) {
  Rng rng(4);
  Buffers b;
  const std::size_t n = (std::size_t{1} << 20) + 1237;
  b.fill(rng, n + 16);
  for_each_target([&](const std::string& t) {
    check_all(rng.frame(), b, 0, n, {}, t);
    // Streaming stores behind a misaligned head (13, 5, 1 or 0 vertices before alignment).
    check_all(rng.frame(), b, 3, n, {.threads = 2, .stores = BatchOptions::Stores::kStreaming}, t);
    check_all(rng.frame(), b, 1, 70001, {.threads = 3}, t);  // three threads capped to the pool
  });
}

// Every packed-normal bit pattern of the low 24 bits, against unpack_normal + light_vertex (the
// sanitizer build: every 16th high byte, tests/support/sanitizer_build.hpp).
TEST_F(BatchPerTarget, EveryPackedNormal) {
  Rng rng(5);
  const FrameLighting f = rng.frame();
  std::vector<std::uint32_t> in(1 << 16);
  std::vector<Rgb> out(in.size()), want(in.size());
  for_each_target([&](const std::string&) {
    for (std::uint32_t hi = 0; hi < 256; hi += test::sweep_step(16)) {
      for (std::uint32_t lo = 0; lo < in.size(); ++lo) in[lo] = (hi << 16) | lo | (lo << 24);
      light_vertices_packed(f, in, out, {.threads = 1});
      for (std::size_t i = 0; i < in.size(); ++i) want[i] = light_vertex(f, unpack_normal(in[i]));
      ASSERT_TRUE(same_rgb(out, want)) << "high byte " << hi;
    }
  });
}

// The SIMD RGBA8 conversion (trunc(float(c·255)), not to_byte's remainder test; their
// agreement over the unit interval is checked by ToByte.MatchesDoubleTruncationOverTheUnitInterval)
// against to_byte on every target, for every float within 2048 ulps of each k/255 and every
// 13th float of [2^-9, 1] and every 4099th below: with sun = (1, 0, 0), sun_rgb = 1,
// ambient = 0 and normal (c, 0, 0), light_vertex gives exactly c (c·1 + (0·0 + 0·0) = c), so
// the kernel's byte must be to_byte(c). Also c above 1 and negative c. The sanitizer build takes
// every 16th of the strided floats and every 16th float of each window.
TEST_F(BatchPerTarget, SimdBytesMatchToByte) {
  FrameLighting f;
  f.sun = Vec3{1.0f, 0.0f, 0.0f};
  f.sun_rgb = Vec3{1.0f, 1.0f, 1.0f};
  f.ambient_rgb = Vec3{0.0f, 0.0f, 0.0f};
  f.ndotl_floor = -std::numeric_limits<float>::infinity();
  f.ceiling = std::numeric_limits<float>::infinity();
  FrameLighting g = f;  // the kernels' non-negative fast path: floor 0, ceiling 1
  g.ndotl_floor = 0.0f;
  g.ceiling = 1.0f;
  const std::uint32_t one = std::bit_cast<std::uint32_t>(1.0f);
  const std::uint32_t low = std::bit_cast<std::uint32_t>(1.0f / 512.0f);
  std::vector<float> x, zero;
  const auto thin = static_cast<std::uint32_t>(test::sweep_step(16));
  for (std::uint32_t b = 0; b < low; b += 4099 * thin) x.push_back(std::bit_cast<float>(b));
  for (std::uint32_t b = low; b <= one; b += 13 * thin) x.push_back(std::bit_cast<float>(b));
  for (int k = 1; k <= 255; ++k) {
    const std::uint32_t mid = std::bit_cast<std::uint32_t>(static_cast<float>(k) / 255.0f);
    for (std::uint32_t b = mid - 2048; b <= mid + 2048 && b <= one; b += thin) {
      x.push_back(std::bit_cast<float>(b));
    }
  }
  for (float v : {1.5f, 255.0f, -0.0f, -0.5f}) x.push_back(v);
  zero.assign(x.size(), 0.0f);
  std::vector<Rgba8> want(x.size()), out(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    want[i] = to_rgba8(light_vertex(f, Vec3{x[i], 0.0f, 0.0f}));
    ASSERT_EQ(want[i], to_rgba8(light_vertex(g, Vec3{x[i], 0.0f, 0.0f})));
  }
  for_each_target([&](const std::string&) {
    for (const FrameLighting& frame : {f, g}) {
      light_vertices(frame, NormalsSoA{x, zero, zero}, out, {.threads = 1});
      ASSERT_TRUE(same_rgba8(out, want));
    }
  });
}

// Two threads relighting big batches at once: the pool serves one, the other runs inline.
TEST(Batch, ConcurrentCallersAgree) {
  Rng rng(6);
  const std::size_t n = 300000;
  std::vector<std::uint32_t> normals(n);
  for (auto& p : normals) p = pack_normal(rng.normal());
  const FrameLighting f1 = rng.frame(), f2 = rng.frame();
  std::vector<Rgba8> want1(n), want2(n), got1(n), got2(n);
  light_vertices_scalar_packed(f1, normals, want1);
  light_vertices_scalar_packed(f2, normals, want2);
  for (int round = 0; round < 10; ++round) {
    std::thread other([&] { light_vertices_packed(f2, normals, got2); });
    light_vertices_packed(f1, normals, got1);
    other.join();
    ASSERT_TRUE(same_rgba8(got1, want1));
    ASSERT_TRUE(same_rgba8(got2, want2));
  }
}

TEST(Batch, ScalarLoopsMatchLightVertex) {
  Rng rng(7);
  std::vector<Vec3> n(1000);
  std::vector<std::uint32_t> p(1000);
  for (std::size_t i = 0; i < n.size(); ++i) {
    n[i] = rng.normal();
    p[i] = rng.u32();
  }
  const FrameLighting f = rng.frame();
  std::vector<Rgb> out(n.size());
  std::vector<Rgba8> out8(n.size());
  light_vertices_scalar(f, n, out);
  light_vertices_scalar_packed(f, p, out8);
  for (std::size_t i = 0; i < n.size(); ++i) {
    EXPECT_EQ(out[i], light_vertex(f, n[i]));
    EXPECT_EQ(out8[i], to_rgba8(light_vertex(f, unpack_normal(p[i]))));
  }
}

// The span sizes guard memory (the kernels write out.size() elements from normals.size() inputs),
// so a mismatch stops the program in every build, release included, naming the condition.
TEST(BatchDeathTest, SizeMismatchStopsInEveryBuild) {
  const FrameLighting f = make_frame_lighting(LightingState{}, LightingModel{});
  std::vector<Vec3> normals(8, Vec3{0.0f, 0.0f, 1.0f});
  std::vector<Rgb> rgb(7);
  std::vector<Rgba8> rgba(9);
  std::vector<std::uint32_t> packed(8);
  std::vector<float> x(8), y(8), z(7);
  EXPECT_DEATH(light_vertices(f, std::span<const Vec3>(normals), std::span<Rgb>(rgb)),
               "light_vertices.*the normals and the output differ in size");
  EXPECT_DEATH(light_vertices(f, std::span<const Vec3>(normals), std::span<Rgba8>(rgba)),
               "the normals and the output differ in size");
  EXPECT_DEATH(light_vertices_packed(f, packed, std::span<Rgb>(rgb)),
               "the normals and the output differ in size");
  std::vector<Rgb> rgb8(8);
  EXPECT_DEATH(light_vertices(f, NormalsSoA{x, y, z}, std::span<Rgb>(rgb8)),
               "the normals \\(x, y, z\\) and the output differ in size");
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
