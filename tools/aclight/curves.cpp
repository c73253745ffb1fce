// `aclight curves REGION [--group N] [--time S] -o FILE.png`: one day of a day group, plotted with
// cairo: ambient level and sun brightness, sun pitch and heading, the fog range, and colour
// strips of the ambient, sun and fog colours, keyframe positions marked, night hours shaded.
// Every sample is snapshot_at(region, {t, group}): what a light tick at that t produces.
#include "curves.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "aclight/calendar.hpp"
#include "aclight/file_io.hpp"
#include "aclight/load_region.hpp"
#include "aclight/sky.hpp"
#include "command.hpp"
#include "moment.hpp"
#include "sky_json.hpp"

namespace aclight::cli {
inline namespace ACLIGHT_FILE_LOCAL {

struct CurvesArgs {
  std::string region;
  std::string group;
  std::string time;
  std::string output;
  int width = 1400;
  bool lenient = false;
};

struct Sample {
  float t;
  AtmosphereSnapshot snap;
  SunAngles angles;
};

struct Rgbd {
  double r, g, b;
};

constexpr Rgbd kAmbientLine{0.16, 0.42, 0.85};
constexpr Rgbd kAmbientRawLine{0.55, 0.70, 0.95};
constexpr Rgbd kSunLine{0.90, 0.55, 0.05};
constexpr Rgbd kHeadingLine{0.55, 0.25, 0.70};
constexpr Rgbd kPitchLine{0.10, 0.60, 0.35};
constexpr Rgbd kFogMinLine{0.45, 0.45, 0.45};
constexpr Rgbd kFogMaxLine{0.15, 0.15, 0.15};

void set(cairo_t* cr, Rgbd c, double a = 1.0) {
  cairo_set_source_rgba(cr, c.r, c.g, c.b, a);
}
void set(cairo_t* cr, Color8 c) {
  cairo_set_source_rgb(cr, c.r / 255.0, c.g / 255.0, c.b / 255.0);
}

void text(cairo_t* cr, double x, double y, const std::string& s, double size, double align = 0.0,
          bool bold = false) {
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_move_to(cr, x - align * e.x_advance, y);
  cairo_show_text(cr, s.c_str());
}

std::string fmt(double v, const char* f = "%g") {
  char buf[32];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// A plot panel: x maps t ∈ [0, 1] to [x0, x1]; y maps [lo, hi] to [y1, y0].
struct Panel {
  double x0, x1, y0, y1, lo, hi;
  double x(double t) const { return x0 + t * (x1 - x0); }
  double y(double v) const { return y1 - (v - lo) / (hi - lo) * (y1 - y0); }
};

void frame_panel(cairo_t* cr, const Panel& p, const std::string& title, double step,
                 const char* tick_fmt, const std::string& unit) {
  // Horizontal grid and y ticks.
  cairo_set_line_width(cr, 1.0);
  for (double v = std::ceil(p.lo / step) * step; v <= p.hi + 1e-9; v += step) {
    cairo_set_source_rgba(cr, 0, 0, 0, std::abs(v) < 1e-9 ? 0.35 : 0.10);
    cairo_move_to(cr, p.x0, std::round(p.y(v)) + 0.5);
    cairo_line_to(cr, p.x1, std::round(p.y(v)) + 0.5);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    text(cr, p.x0 - 8, p.y(v) + 4, fmt(v, tick_fmt), 11, 1.0);
  }
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  text(cr, p.x0, p.y0 - 8, title, 14, 0.0, true);
  // The unit, rotated, left of the ticks.
  cairo_save(cr);
  cairo_translate(cr, p.x0 - 56, (p.y0 + p.y1) / 2);
  cairo_rotate(cr, -M_PI / 2);
  cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
  text(cr, 0, 0, unit, 11, 0.5);
  cairo_restore(cr);
  cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
  cairo_rectangle(cr, p.x0 + 0.5, p.y0 + 0.5, p.x1 - p.x0 - 1, p.y1 - p.y0 - 1);
  cairo_stroke(cr);
}

template <class F>
void curve(cairo_t* cr, const Panel& p, const std::vector<Sample>& samples, Rgbd c, double width,
           F value, bool dashed = false) {
  set(cr, c);
  cairo_set_line_width(cr, width);
  if (dashed) {
    const double d[] = {6.0, 4.0};
    cairo_set_dash(cr, d, 2, 0);
  }
  bool pen = false;
  for (const Sample& s : samples) {
    const double v = value(s);
    if (!std::isfinite(v)) {
      pen = false;
      continue;
    }
    const double yy = std::clamp(p.y(v), p.y0, p.y1);
    if (pen) {
      cairo_line_to(cr, p.x(s.t), yy);
    } else {
      cairo_move_to(cr, p.x(s.t), yy);
      pen = true;
    }
  }
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0);
}

void legend(cairo_t* cr, const Panel& p, const std::vector<std::pair<std::string, Rgbd>>& items) {
  double x = p.x1 - 10;
  for (auto it = items.rbegin(); it != items.rend(); ++it) {
    cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, 12);
    cairo_text_extents_t e;
    cairo_text_extents(cr, it->first.c_str(), &e);
    x -= e.x_advance;
    cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
    text(cr, x, p.y0 - 8, it->first, 12);
    x -= 26;
    set(cr, it->second);
    cairo_set_line_width(cr, 3);
    cairo_move_to(cr, x, p.y0 - 12);
    cairo_line_to(cr, x + 20, p.y0 - 12);
    cairo_stroke(cr);
    x -= 18;
  }
}

}  // namespace ACLIGHT_FILE_LOCAL

Result<CurvesPng> curves_png(const Region& region, const Moment& base, int width) {
  if (width < 600 || width > 8000)
    return Error{ErrorCode::kBadValue, "--width must be in [600, 8000]"};
  // Layout.
  const int W = width;
  const double left = 112, right = 34;
  const double plot_w = W - left - right;
  const int n = static_cast<int>(plot_w) + 1;
  std::vector<Sample> samples;
  samples.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    Moment m = base;
    m.t = static_cast<float>(static_cast<double>(i) / (n - 1));
    Result<AtmosphereSnapshot> s = snapshot_at(region, m);
    if (!s) return s.error();
    const DayGroup& g = region.sky->day_groups[static_cast<std::size_t>(s->day_group)];
    samples.push_back(Sample{*m.t, std::move(s).value(), sun_angles(g, *m.t)});
  }
  const int group_index = samples.front().snap.day_group;
  const DayGroup& group = region.sky->day_groups[static_cast<std::size_t>(group_index)];

  const double key_row = 92;
  double top = 112;
  const Panel bright{left,
                     left + plot_w,
                     top + 22,
                     top + 262,
                     0.0,
                     std::max(1.0, std::ceil(std::max_element(samples.begin(), samples.end(),
                                                              [](const Sample& a, const Sample& b) {
                                                                return a.snap.dir_bright <
                                                                       b.snap.dir_bright;
                                                              })
                                                 ->snap.dir_bright *
                                             5.0) /
                                       5.0)};
  top = bright.y1 + 40;
  const Panel angles{left, left + plot_w, top + 22, top + 262, -90.0, 360.0};
  top = angles.y1 + 40;
  double fog_hi = 500.0;
  for (const Sample& s : samples) fog_hi = std::max(fog_hi, static_cast<double>(s.snap.fog.max));
  fog_hi = std::ceil(fog_hi / 500.0) * 500.0;
  const Panel fog{left, left + plot_w, top + 22, top + 182, 0.0, fog_hi};
  top = fog.y1 + 34;
  const double strip_h = 30, strip_gap = 10;
  const double strips_top = top + 8;
  const double axis_y = strips_top + 3 * strip_h + 2 * strip_gap;
  const int H = static_cast<int>(axis_y + 70);

  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, W, H);
  cairo_t* cr = cairo_create(surface);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);

  // Title.
  cairo_set_source_rgb(cr, 0.05, 0.05, 0.05);
  text(cr, left, 34,
       region.name + ": day group " + std::to_string(group_index) + " \"" + group.name + "\"", 20,
       0.0, true);
  cairo_set_source_rgb(cr, 0.35, 0.35, 0.35);
  text(cr, left, 56,
       "one day as a light tick sees it (retail: 0.2 minimum ambient, per-byte truncated colours, "
       "degree lerp); " +
           std::to_string(group.sky_times.size()) + " keyframes",
       12);

  // Night hours shaded behind every panel (GameTime times_of_day is_night), merged into runs so
  // no seams show between adjacent night hours.
  const auto& hours = region.game_time.times_of_day;
  std::vector<std::pair<double, double>> nights;
  for (std::size_t k = 0; k < hours.size(); ++k) {
    if (!hours[k].is_night) continue;
    const double a = std::clamp(static_cast<double>(hours[k].start), 0.0, 1.0);
    const double b =
        k + 1 < hours.size() ? std::clamp(static_cast<double>(hours[k + 1].start), 0.0, 1.0) : 1.0;
    if (!nights.empty() && std::abs(nights.back().second - a) < 1e-9) {
      nights.back().second = b;
    } else {
      nights.emplace_back(a, b);
    }
  }
  for (const auto& [a, b] : nights) {
    for (const Panel* p : {&bright, &angles, &fog}) {
      cairo_set_source_rgb(cr, 0.92, 0.93, 0.97);
      cairo_rectangle(cr, std::round(p->x(a)), p->y0, std::round(p->x(b)) - std::round(p->x(a)),
                      p->y1 - p->y0);
      cairo_fill(cr);
    }
  }
  // Where the keyframes define no fog: hatched grey in the fog panel.
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (samples[i].snap.fog.enabled) continue;
    cairo_set_source_rgba(cr, 0.6, 0.2, 0.2, 0.12);
    cairo_rectangle(cr, fog.x(samples[i].t) - 0.5, fog.y0, 1.0, fog.y1 - fog.y0);
    cairo_fill(cr);
  }

  frame_panel(cr, bright, "Ambient level and sun brightness", 0.2, "%.1f", "level / |sun|");
  frame_panel(cr, angles, "Sun angles", 45.0, "%.0f", "degrees");
  frame_panel(cr, fog, "Fog range", fog_hi / 5.0, "%.0f", "world units");

  // Keyframe positions: dotted verticals through all panels and strips; numbered triangles in
  // their own row above the first panel (labels of close keys step up a line).
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  text(cr, left - 8, key_row + 4, "keyframes", 11, 1.0);
  double last_label_x = -1e9;
  int stagger = 0;
  for (std::size_t k = 0; k < group.sky_times.size(); ++k) {
    const double t = group.sky_times[k].begin;
    if (!(t >= 0.0 && t <= 1.0)) continue;
    const double xx = std::round(bright.x(t)) + 0.5;
    cairo_set_source_rgba(cr, 0.1, 0.1, 0.1, 0.45);
    cairo_set_line_width(cr, 1.0);
    const double d[] = {2.0, 3.0};
    cairo_set_dash(cr, d, 2, 0);
    cairo_move_to(cr, xx, key_row + 8);
    cairo_line_to(cr, xx, axis_y);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    cairo_move_to(cr, xx - 4, key_row + 1);
    cairo_line_to(cr, xx + 4, key_row + 1);
    cairo_line_to(cr, xx, key_row + 8);
    cairo_close_path(cr);
    cairo_fill(cr);
    stagger = (xx - last_label_x < 16) ? stagger + 1 : 0;
    last_label_x = xx;
    cairo_set_source_rgb(cr, 0.25, 0.25, 0.25);
    text(cr, xx + (stagger ? 8.0 * stagger : 0.0), key_row - 3 - 11.0 * stagger, std::to_string(k),
         10, 0.5);
  }

  // Curves.
  curve(
      cr, bright, samples, kAmbientRawLine, 1.5,
      [](const Sample& s) { return static_cast<double>(s.snap.ambient_level_raw); }, true);
  curve(cr, bright, samples, kAmbientLine, 2.5,
        [](const Sample& s) { return static_cast<double>(s.snap.amb_bright); });
  curve(cr, bright, samples, kSunLine, 2.5,
        [](const Sample& s) { return static_cast<double>(s.snap.dir_bright); });
  legend(cr, bright,
         {{"ambient level", kAmbientLine},
          {"before 0.2 minimum", kAmbientRawLine},
          {"sun brightness |S|", kSunLine}});
  curve(cr, angles, samples, kHeadingLine, 2.5, [](const Sample& s) { return s.angles.heading; });
  curve(cr, angles, samples, kPitchLine, 2.5, [](const Sample& s) { return s.angles.pitch; });
  legend(cr, angles,
         {{"heading (compass, 90 = east)", kHeadingLine}, {"pitch (elevation)", kPitchLine}});
  curve(cr, fog, samples, kFogMinLine, 2.0, [](const Sample& s) {
    return s.snap.fog.enabled ? static_cast<double>(s.snap.fog.min) : NAN;
  });
  curve(cr, fog, samples, kFogMaxLine, 2.5, [](const Sample& s) {
    return s.snap.fog.enabled ? static_cast<double>(s.snap.fog.max) : NAN;
  });
  legend(cr, fog, {{"fog start (min)", kFogMinLine}, {"fog end (max)", kFogMaxLine}});

  // Colour strips.
  const char* strip_names[] = {"ambient colour", "sun colour", "fog colour"};
  for (int k = 0; k < 3; ++k) {
    const double y = strips_top + k * (strip_h + strip_gap);
    for (const Sample& s : samples) {
      if (k == 2 && !s.snap.fog.enabled) {
        cairo_set_source_rgb(cr, 0.85, 0.85, 0.85);
      } else {
        set(cr, k == 0 ? s.snap.amb_color_raw : k == 1 ? s.snap.dir_color_raw : s.snap.fog.color);
      }
      cairo_rectangle(cr, bright.x(s.t) - 0.5, y, 1.5, strip_h);
      cairo_fill(cr);
    }
    cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
    cairo_set_line_width(cr, 1.0);
    cairo_rectangle(cr, left + 0.5, y + 0.5, plot_w - 1, strip_h - 1);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
    text(cr, left - 8, y + strip_h / 2 + 4, strip_names[k], 11, 1.0);
  }
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  text(cr, left, strips_top - 8, "Colours (raw bytes, as lerped)", 14, 0.0, true);

  // X axis: t ticks and hour names.
  cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
  for (int i = 0; i <= 8; ++i) {
    const double t = i / 8.0;
    const double xx = std::round(bright.x(t)) + 0.5;
    cairo_set_line_width(cr, 1.0);
    cairo_move_to(cr, xx, axis_y);
    cairo_line_to(cr, xx, axis_y + 6);
    cairo_stroke(cr);
    text(cr, xx, axis_y + 19, fmt(t, "%.3g"), 11, 0.5);
  }
  for (std::size_t k = 0; k < hours.size(); k += 2) {
    const double t = hours[k].start;
    if (!(t >= 0.0 && t < 1.0)) continue;
    cairo_set_source_rgb(cr, 0.4, 0.4, 0.5);
    text(cr, bright.x(t) + 3, axis_y + 36, hours[k].name, 10);
  }
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  text(cr, left + plot_w / 2, axis_y + 58,
       "day fraction t   (shaded: night hours; dotted: keyframes)", 13, 0.5);

  cairo_destroy(cr);
  // Encoded in memory, then written with the library's atomic writer (aclight/file_io.hpp).
  std::vector<std::uint8_t> png;
  const cairo_status_t st = cairo_surface_write_to_png_stream(
      surface,
      [](void* closure, const unsigned char* data, unsigned int length) {
        auto* bytes = static_cast<std::vector<std::uint8_t>*>(closure);
        bytes->insert(bytes->end(), data, data + length);
        return CAIRO_STATUS_SUCCESS;
      },
      &png);
  cairo_surface_destroy(surface);
  if (st != CAIRO_STATUS_SUCCESS) {
    return Error{ErrorCode::kIo, std::string("cannot encode PNG: ") + cairo_status_to_string(st)};
  }
  return CurvesPng{std::move(png), W, H, group_index, group.name};
}

inline namespace ACLIGHT_FILE_LOCAL {

int run_curves(const CurvesArgs& args) {
  Moment base;
  if (!args.group.empty()) {
    MomentArgs ma;
    ma.t = "0";
    ma.group = args.group;
    Result<Moment> m = to_moment(ma);
    if (!m) return fail_usage(m.error());
    base.group = m->group;
  }
  if (!args.time.empty()) {
    Result<double> s = parse_server_time(args.time);
    if (!s) return fail_usage(s.error());
    base.server_seconds = *s;
  }
  if (args.width < 600 || args.width > 8000) return fail_usage("--width must be in [600, 8000]");
  Result<Region> region_r = load_region_arg(args.region, args.lenient);
  if (!region_r) return fail(region_r.error());
  const Region& region = *region_r;

  Result<CurvesPng> png = curves_png(region, base, args.width);
  if (!png) return fail(png.error());
  if (Status written = write_file_atomic(args.output, png->bytes); !written)
    return fail(written.error());
  std::cerr << "wrote " << args.output << " (" << png->width << "x" << png->height << ", day group "
            << png->day_group << " \"" << png->day_group_name << "\")\n";
  return 0;
}

CommandRegistrar reg{
    "curves", "PNG plot of one day's lighting, fog and sun angles", [](CLI::App& app) -> Runner {
      auto args = std::make_shared<CurvesArgs>();
      app.add_option("REGION", args->region, "client_portal.dat, region JSON, or 'builtin'")
          ->required();
      app.add_option("--group", args->group,
                     "day group N (default: the calendar's day group for --time, "
                     "else day 0 of the zero year)");
      app.add_option("--time", args->time, "server seconds whose calendar day picks the day group");
      app.add_option("-o,--output", args->output, "output PNG file")->required();
      app.add_option("--width", args->width, "image width in pixels (600..8000)");
      add_lenient_flag(app, args->lenient);
      return [args] { return run_curves(*args); };
    }};

}  // namespace ACLIGHT_FILE_LOCAL
}  // namespace aclight::cli
