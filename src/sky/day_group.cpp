// SkyDesc::CalcPresentDayGroup (docs/sky.md "Day groups, brackets, lerps"). chance_of_occur is
// never read: the choice is a uniform hash of the calendar day.
#include <cstdint>

#include "aclight/sky.hpp"

namespace aclight {

std::uint32_t day_group_hash(std::int32_t day, std::int32_t days_per_year, std::int32_t year) {
  // Item 2: all in 32-bit wrapping arithmetic (done unsigned to avoid signed overflow UB).
  const std::uint32_t s =
      static_cast<std::uint32_t>(day) +
      static_cast<std::uint32_t>(days_per_year) * static_cast<std::uint32_t>(year);
  return 1782775218u * s + 0x8ABE1652u;  // − 1967253934 ≡ + 0x8ABE1652 (mod 2³²)
}

int present_day_group(std::int32_t day, std::int32_t days_per_year, std::int32_t year,
                      std::size_t num_groups) {
  // Item 3: floor(x·2⁻³²·n) is exact in double, so it equals (x·n) >> 32.
  const std::uint64_t x = day_group_hash(day, days_per_year, year);
  const std::uint64_t g = (x * static_cast<std::uint64_t>(num_groups)) >> 32;
  return g >= num_groups ? 0 : static_cast<int>(g);  // item 4
}

int present_day_group(const SkyDesc& sky, const CalendarTime& when, std::int32_t days_per_year) {
  return present_day_group(when.day, days_per_year, when.year, sky.day_groups.size());
}

}  // namespace aclight
