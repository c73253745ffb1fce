// DayGroup::GetTimeOfDay (docs/sky.md "Day groups, brackets, lerps").
#include <algorithm>

#include "aclight/sky.hpp"

namespace aclight {

std::optional<Bracket> bracket(const DayGroup& group, float t, const SkyOptions& options) {
  const auto& keys = group.sky_times;
  const std::size_t n = keys.size();
  if (n == 0) return std::nullopt;  // item 1
  // Item 2: key 0 is never compared, so t < keys[0].begin stays in bracket 0 (extrapolation).
  std::size_t i = 0;
  while (i + 1 < n && keys[i + 1].begin <= t) ++i;
  Bracket b;
  b.before = i;
  const double t_d = t;
  const double begin = keys[i].begin;
  if (i == n - 1) {
    // Item 4: wrap toward keys[0] over a span of 1.0 − last.begin, whatever keys[0].begin is.
    b.after = 0;
    b.ratio = static_cast<float>((t_d - begin) / (1.0 - begin));
  } else {
    b.after = i + 1;
    b.ratio = static_cast<float>((t_d - begin) / (static_cast<double>(keys[i + 1].begin) - begin));
  }
  if (options.clamped_ratio) {                                  // NON-RETAIL
    b.ratio = b.ratio > 0.0f ? std::min(b.ratio, 1.0f) : 0.0f;  // NaN → 0
  }
  return b;
}

}  // namespace aclight
