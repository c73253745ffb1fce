// libFuzzer: arbitrary bytes as a PNG (decode_png_rgba, the reader behind `aclight diff`). A PNG
// that decodes must give exactly width·height·4 bytes within the size bound; anything else must
// be an error, never a crash or an unbounded allocation.
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "aclight/image.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto image = aclight::decode_png_rgba({data, size}, "fuzz input");
  if (!image.ok()) {
    if (image.error().message.rfind("fuzz input: ", 0) != 0) std::abort();  // names the source
    return 0;
  }
  if (image->width <= 0 || image->height <= 0) std::abort();
  const auto pixels = static_cast<std::uint64_t>(image->width) * image->height;
  if (pixels > aclight::kMaxPngPixels || image->rgba.size() != pixels * 4) std::abort();
  return 0;
}
