// Test helper: whether this test program is the sanitizer build's (ACLIGHT_SANITIZE, set by
// aclight_add_test), and how many of an exhaustive sweep it runs there.
//
// The release build runs every sweep in full: every packed normal, 50 states × 100,000 normals
// of GL parity, every synthetic record through the CLI. The sanitizer build exists to catch
// memory and undefined-behaviour errors, which a sweep meets on its first few cases, since each
// case runs the same code on different numbers; there it runs a stated fraction of each sweep
// (docs/building.md "Build time"), so that `make test` stays inside CI's 15 minutes.
#pragma once

#include <cstddef>

namespace aclight::test {

#ifdef ACLIGHT_SANITIZER_BUILD
inline constexpr bool kSanitizerBuild = true;
#else
inline constexpr bool kSanitizerBuild = false;
#endif

// `full` in the release build; in the sanitizer build `full / divisor`, at least 1.
constexpr std::size_t sweep_count(std::size_t full, std::size_t divisor) {
  if (!kSanitizerBuild) return full;
  const std::size_t n = full / divisor;
  return n == 0 ? 1 : n;
}

// The step between sampled items of a sweep: 1 in the release build, `step` in the sanitizer build.
constexpr std::size_t sweep_step(std::size_t step) { return kSanitizerBuild ? step : 1; }

}  // namespace aclight::test
