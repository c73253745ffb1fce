// `aclight extract DAT --contact-sheet FILE` (see texture_export.hpp): every RenderSurface of a
// dat on one picture, drawn with cairo (the CLI links it for `curves`): each texture scaled to
// its tile with nearest-neighbour sampling and composited over a checkerboard, so transparent
// texels show as the checks, and labelled with its id, format and size.
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "aclight/asset_type.hpp"
#include "aclight/record_id.hpp"
#include "aclight/texture.hpp"
#include "texture_export.hpp"

namespace aclight::cli {

namespace {

constexpr int kPad = 6;
constexpr int kLabelHeight = 30;
constexpr double kFont = 11.0;
constexpr std::uint64_t kMaxSheetPixels = std::uint64_t{1} << 27;

// `img` scaled to fit side × side (aspect kept) as a premultiplied cairo ARGB32 surface.
cairo_surface_t* scaled_surface(const RgbaImage& img, int side, int& w, int& h) {
  const double scale =
      std::min(static_cast<double>(side) / img.width, static_cast<double>(side) / img.height);
  w = std::max(1, static_cast<int>(std::floor(img.width * scale)));
  h = std::max(1, static_cast<int>(std::floor(img.height * scale)));
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h);
  cairo_surface_flush(s);
  unsigned char* data = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  for (int y = 0; y < h; ++y) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
    const int sy = std::min(img.height - 1, static_cast<int>(y / scale));
    for (int x = 0; x < w; ++x) {
      const int sx = std::min(img.width - 1, static_cast<int>(x / scale));
      const std::uint8_t* p = &img.rgba[(static_cast<std::size_t>(sy) * img.width + sx) * 4];
      const std::uint32_t a = p[3];
      const auto pre = [a](std::uint32_t c) { return (c * a + 127) / 255; };
      row[x] = (a << 24) | (pre(p[0]) << 16) | (pre(p[1]) << 8) | pre(p[2]);
    }
  }
  cairo_surface_mark_dirty(s);
  return s;
}

void checkerboard(cairo_t* cr, double x, double y, int w, int h) {
  const int check = 8;
  for (int cy = 0; cy < h; cy += check) {
    for (int cx = 0; cx < w; cx += check) {
      const bool dark = ((cx / check) + (cy / check)) % 2 != 0;
      cairo_set_source_rgb(cr, dark ? 0.40 : 0.60, dark ? 0.40 : 0.60, dark ? 0.40 : 0.60);
      cairo_rectangle(cr, x + cx, y + cy, std::min(check, w - cx), std::min(check, h - cy));
      cairo_fill(cr);
    }
  }
}

void label(cairo_t* cr, double x, double y, const std::string& text, double r, double g, double b) {
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, kFont);
  cairo_set_source_rgb(cr, r, g, b);
  cairo_move_to(cr, x, y);
  cairo_show_text(cr, text.c_str());
}

std::string format_text(const RenderSurface& rs) {
  const char* name = pixel_format_name(rs.format);
  return (name ? std::string(name) : format_record_id(static_cast<std::uint32_t>(rs.format))) +
         " " + std::to_string(rs.width) + "x" + std::to_string(rs.height);
}

}  // namespace

Result<RgbaImage> contact_sheet(const TextureSources& sources, const ContactSheetOptions& options,
                                std::size_t& count) {
  ACLIGHT_TRY_ASSIGN(const std::vector<DatEntry> entries, sources.dat.entries());
  const DatKind kind = dat_kind_of_data_set(sources.dat.header().data_set);
  std::vector<std::uint32_t> ids;
  for (const DatEntry& e : entries) {
    if (asset_type_of(e.id, kind) != AssetType::kRenderSurface) continue;
    if (options.limit != 0 && ids.size() == options.limit) break;
    ids.push_back(e.id);
  }
  count = ids.size();
  if (ids.empty()) {
    return Error{ErrorCode::kNotFound,
                 sources.dat.path() + " holds no render surfaces (ids 0x06000000-0x07FFFFFF)"};
  }
  const int tile = std::clamp(options.tile, 16, 1024);
  const int columns = static_cast<int>(
      std::min<std::size_t>(16, static_cast<std::size_t>(std::ceil(std::sqrt(ids.size())))));
  const int rows = static_cast<int>((ids.size() + columns - 1) / columns);
  const int cell_w = tile + 2 * kPad, cell_h = tile + kLabelHeight + 2 * kPad;
  const std::uint64_t pixels = std::uint64_t(columns) * cell_w * std::uint64_t(rows) * cell_h;
  if (pixels > kMaxSheetPixels) {
    return Error{ErrorCode::kBadValue,
                 std::to_string(ids.size()) + " textures make a sheet of " +
                     std::to_string(columns * cell_w) + " x " + std::to_string(rows * cell_h) +
                     " pixels, more than one PNG should hold; use --sheet-tile or --sheet-limit"};
  }
  const int width = columns * cell_w, height = rows * cell_h;
  cairo_surface_t* sheet = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height);
  cairo_t* cr = cairo_create(sheet);
  cairo_set_source_rgb(cr, 0.12, 0.12, 0.14);
  cairo_paint(cr);

  const RecordReader read = texture_reader(sources);
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const double x = static_cast<double>(static_cast<int>(i % columns) * cell_w + kPad);
    const double y = static_cast<double>(static_cast<int>(i / columns) * cell_h + kPad);
    std::string second;
    bool ok = false;
    auto bytes = read(ids[i]);
    if (bytes) {
      auto rs = decode_render_surface(*bytes);
      if (rs) {
        second = format_text(*rs);
        auto img = record_image(sources, ids[i]);
        if (img) {
          int w = 0, h = 0;
          cairo_surface_t* s = scaled_surface(*img, tile, w, h);
          const double ox = x + (tile - w) / 2, oy = y + (tile - h) / 2;
          checkerboard(cr, ox, oy, w, h);
          cairo_set_source_surface(cr, s, ox, oy);
          cairo_paint(cr);
          cairo_surface_destroy(s);
          ok = true;
        } else {
          second += " (" + std::string(error_code_name(img.error().code)) + ")";
        }
      } else {
        second = std::string("bad record (") + error_code_name(rs.error().code) + ")";
      }
    } else {
      second = std::string("unreadable (") + error_code_name(bytes.error().code) + ")";
    }
    if (!ok) {
      cairo_set_source_rgb(cr, 0.45, 0.10, 0.10);
      cairo_rectangle(cr, x, y, tile, tile);
      cairo_fill(cr);
    }
    label(cr, x, y + tile + kFont + 2, format_record_id(ids[i]), 0.95, 0.95, 0.95);
    label(cr, x, y + tile + 2 * kFont + 5, second, ok ? 0.75 : 1.0, ok ? 0.80 : 0.55,
          ok ? 0.85 : 0.55);
  }
  cairo_destroy(cr);
  cairo_surface_flush(sheet);

  RgbaImage out;
  out.width = width;
  out.height = height;
  out.rgba.resize(static_cast<std::size_t>(width) * height * 4);
  const unsigned char* data = cairo_image_surface_get_data(sheet);
  const int stride = cairo_image_surface_get_stride(sheet);
  for (int yy = 0; yy < height; ++yy) {
    const auto* row =
        reinterpret_cast<const std::uint32_t*>(data + static_cast<std::ptrdiff_t>(yy) * stride);
    for (int xx = 0; xx < width; ++xx) {
      std::uint8_t* p = &out.rgba[(static_cast<std::size_t>(yy) * width + xx) * 4];
      p[0] = static_cast<std::uint8_t>(row[xx] >> 16);  // the sheet is opaque: no un-premultiply
      p[1] = static_cast<std::uint8_t>(row[xx] >> 8);
      p[2] = static_cast<std::uint8_t>(row[xx]);
      p[3] = 255;
    }
  }
  cairo_surface_destroy(sheet);
  return out;
}

}  // namespace aclight::cli
