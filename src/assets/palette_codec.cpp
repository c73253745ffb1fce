// Palette records (Palette::UnPack / Pack) and the run-time colour table (Palette::InitLoad);
// docs/assets.md "Palette".
#include <string>

#include "aclight/palette.hpp"
#include "assets/trailing_bytes.hpp"
#include "common/bytes.hpp"

namespace aclight {

Result<Palette> decode_palette(std::span<const std::uint8_t> record) {
  detail::ByteReader r(record, "palette");
  Palette p;
  p.id = r.u32("id");
  const std::uint32_t n = r.count("num_colors", 4);
  if (r.failed()) return r.error();
  p.colors.resize(n);
  for (std::uint32_t i = 0; i < n; ++i) p.colors[i] = r.u32("colors");
  ACLIGHT_TRY(assets::reject_trailing_bytes(r));
  return p;
}

std::vector<std::uint8_t> encode_palette(const Palette& palette) {
  detail::ByteWriter w;
  w.bytes().reserve(8 + 4 * palette.colors.size());
  w.u32(palette.id);
  w.u32(static_cast<std::uint32_t>(palette.colors.size()));
  for (std::uint32_t c : palette.colors) w.u32(c);
  return std::move(w.bytes());
}

std::vector<std::uint32_t> palette_lookup_table(const Palette& palette, bool expand_256) {
  if (!expand_256 || palette.colors.size() != 256) return palette.colors;
  std::vector<std::uint32_t> table(kPaletteExpandedSize);
  for (std::size_t i = 0; i < kPaletteExpandedSize; ++i) table[i] = palette.colors[i >> 3];
  return table;
}

}  // namespace aclight
