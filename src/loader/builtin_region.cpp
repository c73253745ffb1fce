// builtin_region(): the embedded default region `builtin`, parsed once from
// data/builtin_region.json (compiled in by aclight_embed, cmake/Embed.cmake). Contents and the
// choices behind them: docs/sky.md "The builtin region" and data/make_builtin_region.py.
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "aclight/json.hpp"
#include "aclight/load_region.hpp"

namespace aclight {

namespace embedded {
extern const unsigned char builtin_region_json[];
extern const std::size_t builtin_region_json_size;
}  // namespace embedded

const Region& builtin_region() {
  static const Region region = [] {
    const std::string_view text(reinterpret_cast<const char*>(embedded::builtin_region_json),
                                embedded::builtin_region_json_size);
    Result<Region> parsed = region_from_json(text);
    if (!parsed) {
      // The file is part of the build; failing to parse it is a build defect, not bad input.
      std::fprintf(stderr, "aclight: embedded builtin region does not parse: %s\n",
                   parsed.error().message.c_str());
      std::abort();
    }
    return std::move(parsed).value();
  }();
  return region;
}

}  // namespace aclight
