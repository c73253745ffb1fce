// libFuzzer: arbitrary bytes as a SurfaceTexture record. A record that decodes must re-encode to
// exactly the input; the level choice must give one of its levels or an error.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "aclight/texture.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto texture = aclight::decode_surface_texture({data, size});
  if (!texture.ok()) return 0;
  if (aclight::encode_surface_texture(*texture) != std::vector<std::uint8_t>(data, data + size)) {
    std::abort();
  }
  for (bool drop : {false, true}) {
    auto level = aclight::surface_texture_level(*texture, drop);
    const auto& levels = texture->levels;
    if (level.ok() != (levels.size() == 1 || levels.size() == 2)) std::abort();
    if (level.ok() && std::find(levels.begin(), levels.end(), *level) == levels.end()) {
      std::abort();
    }
  }
  return 0;
}
