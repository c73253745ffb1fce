// The PNG encoder of `aclight view`'s /frame (docs/view.md): the same pixels as encode_png_rgba
// (8-bit RGBA, non-interlaced), written for speed instead of size (zlib level 1, the Sub filter on
// every row) so that a 1280 × 720 frame encodes in a few milliseconds.
#pragma once

#include <cstdint>
#include <vector>

#include "aclight/image.hpp"
#include "aclight/result.hpp"

namespace aclight::cli {

Result<std::vector<std::uint8_t>> encode_png_fast(const RgbaImage& image);

}  // namespace aclight::cli
