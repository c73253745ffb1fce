// builtin_region(): the embedded default region `builtin`, parsed once from
// data/builtin_region.json (compiled in by aclight_embed, cmake/Embed.cmake). Contents and the
// choices behind them: docs/sky.md "The builtin region" and data/make_builtin_region.py.
#include <cstddef>
#include <string_view>

#include "aclight/json.hpp"
#include "aclight/load_region.hpp"
#include "common/embedded.hpp"

namespace aclight {

namespace embedded {
extern const unsigned char builtin_region_json[];
extern const std::size_t builtin_region_json_size;
}  // namespace embedded

const Region& builtin_region() {
  static const Region region = detail::embedded_or_die(
      "data/builtin_region.json", region_from_json(std::string_view(
                                      reinterpret_cast<const char*>(embedded::builtin_region_json),
                                      embedded::builtin_region_json_size)));
  return region;
}

}  // namespace aclight
