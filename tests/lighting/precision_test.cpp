// How far the float reference (light_vertex, the definition the GPU matches) is from retail's x87
// evaluation (docs/lighting.md "Float versus x87 double": every expression in double, rounded to
// float only at stores), for the retail-terrain model. The x87 reference below follows
// CLandBlockStruct::calc_lighting (docs/lighting.md "retail-terrain") to the letter. The bounds
// asserted are the ones measured (docs/lighting.md "Float versus x87 double"); a change of
// operation order or rounding points that made the float path worse fails here.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdio>
#include <random>

#include "aclight/lighting.hpp"
#include "support/sanitizer_build.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

struct X87Terrain {
  double sr, sg, sb, AR, AG, AB;
  double sx, sy, sz;
  explicit X87Terrain(const LightingState& s) {
    const double f255 = kByteToFloat;
    auto b2f = [&](std::uint8_t b) { return static_cast<double>(static_cast<float>(b * f255)); };
    // step 3: ar kept in double; ag, ab, sr, sg, sb stored to float; AR = L·ar, AG = ag·L,
    // AB = ab·L in double.
    const double l = s.ambient_level;
    const double ar = s.ambient_color.r * f255;
    AR = l * ar;
    AG = b2f(s.ambient_color.g) * l;
    AB = b2f(s.ambient_color.b) * l;
    sr = b2f(s.sun_color.r);
    sg = b2f(s.sun_color.g);
    sb = b2f(s.sun_color.b);
    sx = s.sun.x;
    sy = s.sun.y;
    sz = s.sun.z;
  }
  // step 4, for vertex index `v` of a block (the association depends on v mod 4).
  Rgb light(Vec3 n, std::size_t v) const {
    double dot = (v % 4 == 1) ? (sz * n.z + sx * n.x) + sy * n.y : (sz * n.z + sy * n.y) + sx * n.x;
    if (dot < 0) dot = 0;
    float r = static_cast<float>(sr * dot + AR);
    float g = static_cast<float>(sg * dot + AG);
    const double bd = dot * sb + AB;
    float b = static_cast<float>(bd > 1.0 ? 1.0 : bd);
    if (r > 1.0f) r = 1.0f;
    if (g > 1.0f) g = 1.0f;
    return Rgb{r, g, b};
  }
};

int x87_byte(float c) {
  return static_cast<int>(std::trunc(static_cast<double>(c) * 255.0));
}

// Retail's vertex normal (CLandBlockStruct::calc_lighting, docs/lighting.md "retail-terrain"):
// float((1/len)·component), len in double.
Vec3 retail_normal(double x, double y, double z) {
  const double len = std::sqrt(x * x + y * y + z * z);
  const double inv = 1.0 / len;
  return Vec3{static_cast<float>(inv * static_cast<float>(x)),
              static_cast<float>(inv * static_cast<float>(y)),
              static_cast<float>(inv * static_cast<float>(z))};
}

struct Stats {
  std::uint64_t vertices = 0, channels_differing = 0, bytes_differing = 0;
  std::uint32_t max_ulps = 0;          // over every output
  std::uint32_t max_ulps_visible = 0;  // over outputs >= 1/256 (one byte step or more)
  double max_abs = 0;                  // absolute difference, in output units (1 = 255 bytes)
  int max_byte = 0;
};

Stats measure(std::uint64_t seed, std::size_t frames, std::size_t per_frame) {
  std::mt19937_64 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), level(0.2, 1.0), bright(0.0, 1.2);
  auto byte = [&] { return static_cast<std::uint8_t>(gen()); };
  Stats st;
  const LightingModel model = LightingModel::preset(LightingModelKind::kRetailTerrain);
  for (std::size_t fi = 0; fi < frames; ++fi) {
    LightingState s;
    s.ambient_level = static_cast<float>(level(gen));
    s.ambient_color = Color8{byte(), byte(), byte(), 255};
    s.sun_color = Color8{byte(), byte(), byte(), 255};
    const Vec3 d = retail_normal(u(gen), u(gen), std::abs(u(gen)) + 0.05);
    const float b = static_cast<float>(bright(gen));
    s.sun = Vec3{d.x * b, d.y * b, d.z * b};
    const FrameLighting f = make_frame_lighting(s, model);
    const X87Terrain ref(s);
    for (std::size_t i = 0; i < per_frame; ++i) {
      const Vec3 n = retail_normal(u(gen), u(gen), std::abs(u(gen)) + 0.02);
      const Rgb a = light_vertex(f, n);
      const Rgb r = ref.light(n, i);
      const float av[3] = {a.r, a.g, a.b}, rv[3] = {r.r, r.g, r.b};
      for (int c = 0; c < 3; ++c) {
        const auto ab = std::bit_cast<std::int32_t>(av[c]), rb = std::bit_cast<std::int32_t>(rv[c]);
        const std::uint32_t ulps = static_cast<std::uint32_t>(ab > rb ? ab - rb : rb - ab);
        if (ulps) ++st.channels_differing;
        if (ulps > st.max_ulps) st.max_ulps = ulps;
        if (rv[c] >= 1.0f / 256 && ulps > st.max_ulps_visible) st.max_ulps_visible = ulps;
        const double abs_diff = std::abs(static_cast<double>(av[c]) - rv[c]);
        if (abs_diff > st.max_abs) st.max_abs = abs_diff;
        const int db = std::abs(to_byte(av[c]) - x87_byte(rv[c]));
        if (db) ++st.bytes_differing;
        if (db > st.max_byte) st.max_byte = db;
      }
      ++st.vertices;
    }
  }
  return st;
}

TEST(Precision, FloatVersusX87DoubleRetailTerrain) {
  // 4 million vertices, 4000 states (the sanitizer build: 400 states, 400,000 vertices).
  const Stats st = measure(20261214, test::sweep_count(4000, 10), 1000);
  std::printf(
      "  %llu vertices: %llu channels differ (max %u ulps; %u ulps for outputs >= 1/256; max "
      "abs %.3g = %.3f·2^-24), %llu bytes differ (max %d)\n",
      static_cast<unsigned long long>(st.vertices),
      static_cast<unsigned long long>(st.channels_differing), st.max_ulps, st.max_ulps_visible,
      st.max_abs, st.max_abs * 16777216.0, static_cast<unsigned long long>(st.bytes_differing),
      st.max_byte);
  // Measured (this seed): max |float − x87| = 3·2^-24 (3 ulps of the binade just below 1.0),
  // 81 ulps relative for outputs >= 1/256 (the relative error of tiny outputs is unbounded
  // when the ambient is 0 and N·S ≈ 0), and 14 of 12 million bytes off by one. 40 million
  // vertices (another seed) gave the same 3·2^-24, 126 ulps and 219 of 120 million bytes.
  EXPECT_LE(st.max_abs, 3.0 / 16777216.0);
  EXPECT_LE(st.max_ulps_visible, 128u);
  EXPECT_LE(st.max_byte, 1);
  EXPECT_LE(st.bytes_differing, st.vertices * 3 / 100000);  // < 1e-5 of the bytes
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
