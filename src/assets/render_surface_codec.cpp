// RenderSurface records (RenderSurface::Serialize) and the size rule; docs/assets.md
// "RenderSurface".
#include <string>

#include "aclight/texture.hpp"
#include "assets/trailing_bytes.hpp"
#include "common/bytes.hpp"

namespace aclight {

namespace {

std::string format_label(PixelFormat f) {
  const char* name = pixel_format_name(f);
  const std::string code = format_record_id(static_cast<std::uint32_t>(f));
  return name ? std::string(name) + " (" + code + ")" : "unknown format " + code;
}

}  // namespace

Result<RenderSurface> decode_render_surface(std::span<const std::uint8_t> record) {
  detail::ByteReader r(record, "render surface");
  RenderSurface s;
  s.id = r.u32("id");
  s.data_category = r.u32("data_category");
  s.width = r.u32("width");
  s.height = r.u32("height");
  s.format = static_cast<PixelFormat>(r.u32("format"));
  const std::size_t length_at = r.offset();
  const std::uint32_t length = r.count("data_length", 1);
  if (r.failed()) return r.error();
  // The size rule: every format but CUSTOM_RAW_JPEG must hold exactly width × height × bpp / 8
  // bytes, so a format retail does not know (bpp 0) needs length 0.
  if (auto expected = render_surface_expected_length(s.format, s.width, s.height);
      expected && *expected != length) {
    r.fail(ErrorCode::kBadValue,
           "data_length " + std::to_string(length) + " at byte offset " +
               std::to_string(length_at) + " is not width × height × bpp / 8 = " +
               std::to_string(s.width) + " × " + std::to_string(s.height) + " × " +
               std::to_string(pixel_format_bits_per_pixel(s.format)) +
               " / 8 = " + std::to_string(*expected) + " for " + format_label(s.format));
    return r.error();
  }
  const std::span<const std::uint8_t> data = r.raw(length, "data");
  s.data.assign(data.begin(), data.end());
  if (pixel_format_is_indexed(s.format)) s.default_palette_id = r.u32("default_palette_id");
  ACLIGHT_TRY(assets::reject_trailing_bytes(r));
  return s;
}

std::vector<std::uint8_t> encode_render_surface(const RenderSurface& surface) {
  detail::ByteWriter w;
  w.bytes().reserve(28 + surface.data.size());
  w.u32(surface.id);
  w.u32(surface.data_category);
  w.u32(surface.width);
  w.u32(surface.height);
  w.u32(static_cast<std::uint32_t>(surface.format));
  w.u32(static_cast<std::uint32_t>(surface.data.size()));
  w.raw(surface.data);
  if (pixel_format_is_indexed(surface.format)) w.u32(surface.default_palette_id);
  return std::move(w.bytes());
}

}  // namespace aclight
