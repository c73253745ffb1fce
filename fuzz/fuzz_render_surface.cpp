// libFuzzer: arbitrary bytes as a RenderSurface record. A record that decodes must re-encode to
// exactly the input; then its texels are decoded (with and without the clipmap rules, through a
// 256-entry palette for the indexed formats) and a decoded image must have width × height × 4
// bytes. The pixel bound is kept small so that claimed JPEG sizes stay fast.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "aclight/texture.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto surface = aclight::decode_render_surface({data, size});
  if (!surface.ok()) return 0;
  if (aclight::encode_render_surface(*surface) != std::vector<std::uint8_t>(data, data + size)) {
    std::abort();
  }
  aclight::Palette palette{surface->default_palette_id, {}};
  for (std::uint32_t i = 0; i < 256; ++i) palette.colors.push_back(0x01000000u * i + i * 0x10101u);
  for (bool clipmap : {false, true}) {
    aclight::TextureDecodeOptions options;
    options.clipmap = clipmap;
    options.expand_256_palette = !clipmap;
    options.dxt_rounding =
        clipmap ? aclight::DxtRounding::kTruncate : aclight::DxtRounding::kNearest;
    options.max_pixels = std::uint64_t{1} << 18;
    auto image = aclight::decode_texture(*surface, &palette, options);
    if (image.ok() && (image->width <= 0 || image->height <= 0 ||
                       image->rgba.size() != std::size_t(image->width) * image->height * 4)) {
      std::abort();
    }
  }
  return 0;
}
