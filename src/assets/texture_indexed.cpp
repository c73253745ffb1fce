// P8 and INDEX16 texels through a palette (docs/assets.md "Palette formats"), the combine of
// ImgTex::CopyIntoData / ImgTex::Combine as CSurface::InitEnd sets it up:
//   - a clipmap surface (type 0x4) makes every index below 8 transparent black, and its combined
//     texture is A8R8G8B8, so the palette's alpha byte is kept;
//   - any other surface gets an X8R8G8B8 texture: the alpha is forced to 255;
//   - an index past the palette's end (retail reads whatever follows) gets the visible error
//     colour of TextureDecodeOptions.
// The palette is first turned into one table of finished RGBA words (rules applied), so the
// per-texel work is a load, a compare and a store.
#include <algorithm>
#include <vector>

#include "assets/texture_internal.hpp"

namespace aclight::assets {

void decode_indexed_texels(bool index16, const std::uint8_t* data, std::uint64_t texels,
                           std::span<const std::uint32_t> table, bool clipmap,
                           std::uint32_t out_of_range_argb, std::uint8_t* out) {
  const std::uint32_t error_word = argb_to_rgba_word(out_of_range_argb);
  // Entries 0..7 exist for a clipmap even when the palette is shorter: they are transparent.
  const std::size_t size = std::min<std::size_t>(
      std::max<std::size_t>(table.size(), clipmap ? 8 : 0), index16 ? 65536 : 256);
  std::vector<std::uint32_t> words(size, error_word);
  for (std::size_t i = 0; i < std::min(size, table.size()); ++i) {
    const std::uint32_t w = argb_to_rgba_word(table[i]);
    words[i] = clipmap ? w : (w | 0xFF000000u);
  }
  if (clipmap) std::fill(words.begin(), words.begin() + 8, 0u);
  const std::uint32_t* lut = words.data();
  const std::uint32_t n = static_cast<std::uint32_t>(size);
  if (index16) {
    for (std::uint64_t i = 0; i < texels; ++i) {
      const std::uint32_t v = detail::load_u16_le(data + 2 * i);
      store_rgba_word(out + 4 * i, v < n ? lut[v] : error_word);
    }
  } else {
    for (std::uint64_t i = 0; i < texels; ++i) {
      const std::uint32_t v = data[i];
      store_rgba_word(out + 4 * i, v < n ? lut[v] : error_word);
    }
  }
}

}  // namespace aclight::assets
