// The `curves` plot (curves.cpp) as PNG bytes, for `curves -o` and `view`'s /curves.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "aclight/region.hpp"
#include "aclight/result.hpp"
#include "aclight/sky.hpp"

namespace aclight::cli {

struct CurvesPng {
  std::vector<std::uint8_t> bytes;
  int width = 0, height = 0;
  int day_group = 0;
  std::string day_group_name;
};

// One day of the day group `base` selects (its group, else the calendar day of its
// server_seconds, else day 0 of the zero year), `width` pixels wide (600..8000; kBadValue
// otherwise).
Result<CurvesPng> curves_png(const Region& region, const Moment& base, int width);

}  // namespace aclight::cli
