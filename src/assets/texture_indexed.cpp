// P8 and INDEX16 texels through a palette (docs/assets.md "Palette formats"), the combine of
// ImgTex::CopyIntoData / ImgTex::Combine as CSurface::InitEnd sets it up:
//   - a clipmap surface (type 0x4) makes every index below 8 transparent black, and its combined
//     texture is A8R8G8B8, so the palette's alpha byte is kept;
//   - any other surface gets an X8R8G8B8 texture: the alpha is forced to 255;
//   - an index past the palette's end (retail reads whatever follows) gets the visible error
//     colour of TextureDecodeOptions.
// The palette is first turned into one table of finished RGBA words (rules applied), so the
// per-texel work is a load, a compare, a table read and a store.
#include <algorithm>
#include <vector>

#include "assets/texture_internal.hpp"

namespace aclight::assets {

namespace {

// Four texels per step: one 8-byte load of indices, four lookups, two 8-byte stores.
template <class Lookup>
void index16_texels(const std::uint8_t* data, std::uint64_t texels, Lookup at, std::uint8_t* out) {
  std::uint64_t i = 0;
  for (; i + 4 <= texels; i += 4) {
    const std::uint64_t q = detail::load_u64_le(data + 2 * i);
    const std::uint32_t w0 = at(static_cast<std::uint32_t>(q & 0xFFFFu));
    const std::uint32_t w1 = at(static_cast<std::uint32_t>((q >> 16) & 0xFFFFu));
    const std::uint32_t w2 = at(static_cast<std::uint32_t>((q >> 32) & 0xFFFFu));
    const std::uint32_t w3 = at(static_cast<std::uint32_t>(q >> 48));
    store_rgba_word_pair(out + 4 * i, w0, w1);
    store_rgba_word_pair(out + 4 * i + 8, w2, w3);
  }
  for (; i < texels; ++i) store_rgba_word(out + 4 * i, at(detail::load_u16_le(data + 2 * i)));
}

}  // namespace

void decode_indexed_texels(bool index16, const std::uint8_t* data, std::uint64_t texels,
                           std::span<const std::uint32_t> table, bool clipmap,
                           std::uint32_t out_of_range_argb, std::uint8_t* out) {
  // Entries 0..7 exist for a clipmap even when the palette is shorter: they are transparent.
  // For a large INDEX16 texture the table covers all 65536 indices (the entries past the
  // palette hold the error colour), which takes the range test out of the inner loop; building
  // those 256 KiB costs under 2 % of decoding 2^20 texels or more.
  const bool every_index = index16 && texels >= (std::uint64_t{1} << 20);
  const std::uint32_t n =
      every_index
          ? 65536u
          : static_cast<std::uint32_t>(std::min<std::size_t>(
                std::max<std::size_t>(table.size(), clipmap ? 8 : 0), index16 ? 65536 : 256));
  const std::uint32_t error_word = argb_to_rgba_word(out_of_range_argb);
  std::vector<std::uint32_t> words(n, error_word);
  for (std::size_t i = 0; i < std::min<std::size_t>(n, table.size()); ++i) {
    const std::uint32_t w = argb_to_rgba_word(table[i]);
    words[i] = clipmap ? w : (w | 0xFF000000u);
  }
  if (clipmap) std::fill(words.begin(), words.begin() + 8, 0u);
  const std::uint32_t* lut = words.data();
  if (every_index) {
    index16_texels(
        data, texels, [lut](std::uint32_t v) { return lut[v]; }, out);
  } else if (index16) {
    index16_texels(
        data, texels, [lut, n, error_word](std::uint32_t v) { return v < n ? lut[v] : error_word; },
        out);
  } else {
    for (std::uint64_t i = 0; i < texels; ++i) {
      store_rgba_word(out + 4 * i, data[i] < n ? lut[data[i]] : error_word);
    }
  }
}

}  // namespace aclight::assets
