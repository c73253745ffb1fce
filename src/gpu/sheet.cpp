// Labels and contact sheets for the pictures `render --compare` and `demo` write. Text through
// cairo's toy font API (DejaVu Sans from fonts-dejavu-core, through fontconfig).
#include <cairo.h>

#include <algorithm>
#include <cstring>

#include "aclight/gl_sheet.hpp"

namespace aclight {

namespace {

// RgbaImage (r, g, b, a bytes) ⇄ cairo ARGB32 (native-endian premultiplied words). Our images
// are opaque, so premultiplication is the identity.
cairo_surface_t* to_surface(const RgbaImage& img) {
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, img.width, img.height);
  cairo_surface_flush(s);
  unsigned char* data = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  for (int y = 0; y < img.height; ++y) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
    for (int x = 0; x < img.width; ++x) {
      const std::uint8_t* p = &img.rgba[(static_cast<std::size_t>(y) * img.width + x) * 4];
      row[x] = 0xFF000000u | (std::uint32_t{p[0]} << 16) | (std::uint32_t{p[1]} << 8) | p[2];
    }
  }
  cairo_surface_mark_dirty(s);
  return s;
}

void from_surface(cairo_surface_t* s, RgbaImage& img) {
  cairo_surface_flush(s);
  const unsigned char* data = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  for (int y = 0; y < img.height; ++y) {
    const auto* row =
        reinterpret_cast<const std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
    for (int x = 0; x < img.width; ++x) {
      std::uint8_t* p = &img.rgba[(static_cast<std::size_t>(y) * img.width + x) * 4];
      p[0] = static_cast<std::uint8_t>(row[x] >> 16);
      p[1] = static_cast<std::uint8_t>(row[x] >> 8);
      p[2] = static_cast<std::uint8_t>(row[x]);
      p[3] = 255;
    }
  }
}

void text(cairo_t* cr, double x, double y, const std::string& s, double size, Color8 c, bool box,
          bool centre = false) {
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  if (centre) x -= e.x_advance / 2.0;
  const double pad = size * 0.3;
  if (box) {
    cairo_set_source_rgba(cr, 0.0, 0.0, 0.0, 0.55);
    cairo_rectangle(cr, x, y, e.x_advance + 2 * pad, size * 1.25 + pad);
    cairo_fill(cr);
  }
  cairo_set_source_rgb(cr, c.r / 255.0, c.g / 255.0, c.b / 255.0);
  cairo_move_to(cr, x + (box ? pad : 0.0), y + size + (box ? pad * 0.5 : 0.0));
  cairo_show_text(cr, s.c_str());
}

}  // namespace

void draw_label(RgbaImage& image, int x, int y, const std::string& label, double size_px,
                Color8 color) {
  if (image.width <= 0 || image.height <= 0) return;
  cairo_surface_t* s = to_surface(image);
  cairo_t* cr = cairo_create(s);
  text(cr, x, y, label, size_px, color, true);
  cairo_destroy(cr);
  from_surface(s, image);
  cairo_surface_destroy(s);
}

RgbaImage compose_sheet(const std::vector<std::vector<RgbaImage>>& rows,
                        const std::vector<std::string>& row_titles,
                        const std::vector<std::string>& column_titles, const std::string& title) {
  int tile_w = 0, tile_h = 0, cols = 0;
  for (const auto& r : rows) {
    cols = std::max(cols, static_cast<int>(r.size()));
    for (const auto& t : r) {
      tile_w = std::max(tile_w, t.width);
      tile_h = std::max(tile_h, t.height);
    }
  }
  const int gap = 8, left = row_titles.empty() ? gap : 190, head = title.empty() ? 40 : 84;
  RgbaImage out;
  out.width = left + cols * (tile_w + gap);
  out.height = head + static_cast<int>(rows.size()) * (tile_h + gap);
  out.rgba.assign(static_cast<std::size_t>(out.width) * out.height * 4, 0);
  for (std::size_t i = 0; i < out.rgba.size(); i += 4) {
    out.rgba[i] = 24, out.rgba[i + 1] = 26, out.rgba[i + 2] = 30, out.rgba[i + 3] = 255;
  }
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (std::size_t c = 0; c < rows[r].size(); ++c) {
      const RgbaImage& t = rows[r][c];
      const int ox = left + static_cast<int>(c) * (tile_w + gap);
      const int oy = head + static_cast<int>(r) * (tile_h + gap);
      for (int y = 0; y < t.height; ++y) {
        std::memcpy(&out.rgba[(static_cast<std::size_t>(oy + y) * out.width + ox) * 4],
                    &t.rgba[static_cast<std::size_t>(y) * t.width * 4],
                    static_cast<std::size_t>(t.width) * 4);
      }
    }
  }
  cairo_surface_t* s = to_surface(out);
  cairo_t* cr = cairo_create(s);
  const Color8 white{235, 235, 235, 255};
  if (!title.empty()) text(cr, gap, 10, title, 24, white, false);
  for (std::size_t c = 0; c < column_titles.size(); ++c) {
    text(cr, left + static_cast<double>(c) * (tile_w + gap) + tile_w / 2.0, head - 34.0,
         column_titles[c], 20, white, false, true);
  }
  for (std::size_t r = 0; r < row_titles.size() && r < rows.size(); ++r) {
    text(cr, gap, head + static_cast<double>(r) * (tile_h + gap) + tile_h / 2.0 - 12, row_titles[r],
         18, white, false);
  }
  cairo_destroy(cr);
  from_surface(s, out);
  cairo_surface_destroy(s);
  return out;
}

}  // namespace aclight
