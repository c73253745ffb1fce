// libFuzzer: arbitrary bytes as a Palette record. A record that decodes must re-encode to exactly
// the input (the decoder rejects trailing bytes), and its lookup table must have the size
// Palette::InitLoad gives it.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "aclight/palette.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto palette = aclight::decode_palette({data, size});
  if (!palette.ok()) return 0;
  if (aclight::encode_palette(*palette) != std::vector<std::uint8_t>(data, data + size)) {
    std::abort();
  }
  const auto table = aclight::palette_lookup_table(*palette);
  const std::size_t n = palette->colors.size();
  if (table.size() != (n == 256 ? aclight::kPaletteExpandedSize : n)) std::abort();
  return 0;
}
