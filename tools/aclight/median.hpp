// The median of a set of timings, shared by `bench` and `relight-world`.
#pragma once

#include <algorithm>
#include <vector>

namespace aclight::cli {

// v must not be empty.
inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace aclight::cli
