// libFuzzer: arbitrary bytes as a Surface record. A record that decodes must re-encode to exactly
// the input; loading it against an empty dat must give the 1 × 1 swatch (with a texture error for
// a textured record), and the D3D state must be computable.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "aclight/surface.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto surface = aclight::decode_surface({data, size}, 0x08000001u);
  if (!surface.ok()) return 0;
  if (aclight::encode_surface(*surface) != std::vector<std::uint8_t>(data, data + size)) {
    std::abort();
  }
  const aclight::RecordReader none =
      [](std::uint32_t) -> aclight::Result<std::vector<std::uint8_t>> {
    return aclight::Error{aclight::ErrorCode::kNotFound, "empty"};
  };
  const aclight::LoadedSurface loaded = aclight::load_surface(*surface, none);
  if (loaded.textured || loaded.image.rgba.size() != 4) std::abort();
  if (loaded.texture_error.has_value() != surface->textured()) std::abort();
  const aclight::SurfaceRenderState state = aclight::surface_render_state(loaded);
  if (state.alpha_test && !state.blend) std::abort();
  return 0;
}
