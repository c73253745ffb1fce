// The copy probe (aclight/copy_probe.hpp): it really copies, in every mode and split, and the
// bandwidth it reports is the bytes it moved over a positive time. (How fast is not a unit test:
// `aclight bench` and bench_lighting report it.)
#include "aclight/copy_probe.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

std::vector<std::uint8_t> pattern(std::size_t n) {
  std::vector<std::uint8_t> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<std::uint8_t>((i * 131u + 7u) >> 3);
  return v;
}

TEST(CopyProbe, CopiesEveryByteInEveryModeAndSplit) {
  // Sizes that do not divide into the 64-byte shares or 16-byte stores, and an offset that
  // leaves the destination unaligned for the streaming stores.
  for (const std::size_t n :
       {std::size_t{1}, std::size_t{63}, std::size_t{4097}, std::size_t{100003}}) {
    const std::vector<std::uint8_t> src = pattern(n);
    for (const unsigned threads : {1u, 3u, 8u}) {
      for (const bool streaming : {false, true}) {
        std::vector<std::uint8_t> buffer(n + 5, 0);
        const std::span<std::uint8_t> dst(buffer.data() + 5, n);
        const double seconds = timed_copy(src, dst, threads, streaming);
        EXPECT_TRUE(std::isfinite(seconds) && seconds >= 0.0) << seconds;
        EXPECT_TRUE(std::equal(src.begin(), src.end(), dst.begin()))
            << n << " bytes, " << threads << " threads, streaming " << streaming;
        for (int i = 0; i < 5; ++i) EXPECT_EQ(buffer[static_cast<std::size_t>(i)], 0);
      }
    }
  }
}

TEST(CopyProbe, MeasuresSomething) {
  // 2 × 1 MiB moved in a finite, positive time: a finite positive rate. No repeat: zero.
  const double bandwidth = measure_copy_bandwidth(1 << 20, 1, 2);
  EXPECT_TRUE(std::isfinite(bandwidth));
  EXPECT_GT(bandwidth, 0.0);
  EXPECT_EQ(measure_copy_bandwidth(1 << 20, 1, 0), 0.0);
}

TEST(CopyProbeDeathTest, SizeMismatchStops) {
  std::vector<std::uint8_t> src(16), dst(8);
  EXPECT_DEATH(timed_copy(src, dst, 1), "source and destination sizes differ");
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
