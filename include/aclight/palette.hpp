// Palette records (portal dat 0x04xxxxxx, docs/assets.md "Textures and surfaces"): a list of
// 0xAARRGGBB colours that P8 and INDEX16 RenderSurfaces index.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "aclight/export.hpp"
#include "aclight/result.hpp"

namespace aclight {

// Palette::UnPack: u32 id, u32 count, count × ColorARGB (bytes B, G, R, A).
struct Palette {
  std::uint32_t id = 0;
  std::vector<std::uint32_t> colors;  // 0xAARRGGBB
  friend bool operator==(const Palette&, const Palette&) = default;
};

// The size Palette::InitLoad gives a 256-entry palette.
inline constexpr std::size_t kPaletteExpandedSize = 2048;

// Decodes a Palette record. Errors (truncation, a count the bytes cannot hold, bytes after the
// last colour) name the record id and the byte offset.
ACLIGHT_API Result<Palette> decode_palette(std::span<const std::uint8_t> record);
// encode_palette(decode_palette(x)) == x for every record decode_palette accepts.
ACLIGHT_API std::vector<std::uint8_t> encode_palette(const Palette& palette);

// The colour table texture lookups index at run time (Palette::InitLoad): with `expand_256`
// (the retail behaviour, default on) a palette of exactly 256 entries becomes 2048 entries in
// which entry i fills indices 8i … 8i+7, so an INDEX16 texel v reads entry v >> 3. Any other size
// is returned unchanged.
ACLIGHT_API std::vector<std::uint32_t> palette_lookup_table(const Palette& palette,
                                                            bool expand_256 = true);

}  // namespace aclight
