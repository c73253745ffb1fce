// `aclight show DAT ID [--json]` for the texture family (docs/assets.md "Textures and
// surfaces"): palette, surface_texture, render_surface and surface. JSON keys are the contract
// of docs/assets.md; ids and colours print as "0x%08X" strings, floats in shortest round-trip
// form.
#include <iostream>
#include <string>

#include "aclight/palette.hpp"
#include "aclight/record_id.hpp"
#include "aclight/surface.hpp"
#include "aclight/texture.hpp"
#include "command.hpp"
#include "show.hpp"
#include "sky_json.hpp"

inline namespace ACLIGHT_FILE_LOCAL {

using aclight::format_record_id;
using Json = nlohmann::ordered_json;

Json id_or_null(bool present, std::uint32_t id) {
  return present ? Json(format_record_id(id)) : Json(nullptr);
}

int print(const Json& j) {
  std::cout << j.dump(2) << "\n";
  return 0;
}

int show_palette(const aclight::cli::ShowRequest& r) {
  auto p = aclight::decode_palette(r.bytes);
  if (!p) return aclight::cli::fail(p.error());
  if (r.json) {
    Json j = aclight::cli::show_header(r);
    Json colors = Json::array();
    for (std::uint32_t c : p->colors) colors.push_back(format_record_id(c));
    j["colors"] = std::move(colors);
    return print(j);
  }
  std::cout << "palette " << format_record_id(r.id) << ": " << p->colors.size() << " colours";
  for (std::size_t i = 0; i < p->colors.size() && i < 8; ++i) {
    std::cout << (i ? " " : "\n  ") << format_record_id(p->colors[i]);
  }
  std::cout << (p->colors.size() > 8 ? " ...\n" : "\n");
  return 0;
}

int show_surface_texture(const aclight::cli::ShowRequest& r) {
  auto t = aclight::decode_surface_texture(r.bytes);
  if (!t) return aclight::cli::fail(t.error());
  if (r.json) {
    Json j = aclight::cli::show_header(r);
    Json levels = Json::array();
    for (std::uint32_t id : t->levels) levels.push_back(format_record_id(id));
    j["levels"] = std::move(levels);
    j["data_category"] = t->data_category;
    j["texture_type"] = t->texture_type;
    return print(j);
  }
  std::cout << "surface_texture " << format_record_id(r.id) << ": category " << t->data_category
            << ", texture type " << int{t->texture_type} << ", " << t->levels.size()
            << " level(s):";
  for (std::uint32_t id : t->levels) std::cout << " " << format_record_id(id);
  std::cout << "\n";
  return 0;
}

int show_render_surface(const aclight::cli::ShowRequest& r) {
  auto s = aclight::decode_render_surface(r.bytes);
  if (!s) return aclight::cli::fail(s.error());
  const char* name = aclight::pixel_format_name(s->format);
  const bool indexed = aclight::pixel_format_is_indexed(s->format);
  if (r.json) {
    Json j = aclight::cli::show_header(r);
    j["width"] = s->width;
    j["height"] = s->height;
    j["format"] = name ? Json(name) : Json(nullptr);
    j["format_code"] = static_cast<std::uint32_t>(s->format);
    j["data_length"] = s->data.size();
    j["default_palette"] = id_or_null(indexed, s->default_palette_id);
    j["data_category"] = s->data_category;
    return print(j);
  }
  std::cout << "render_surface " << format_record_id(r.id) << ": " << s->width << " x " << s->height
            << " " << (name ? name : "unknown format") << " ("
            << format_record_id(static_cast<std::uint32_t>(s->format)) << "), " << s->data.size()
            << " bytes, category " << s->data_category;
  if (indexed) std::cout << ", palette " << format_record_id(s->default_palette_id);
  std::cout << "\n";
  return 0;
}

Json flag_names(std::uint32_t type) {
  Json names = Json::array();
  for (int bit = 0; bit < 32; ++bit) {
    const std::uint32_t flag = 1u << bit;
    if (!(type & flag)) continue;
    const char* name = aclight::surface_flag_name(flag);
    names.push_back(name ? std::string(name) : format_record_id(flag));
  }
  return names;
}

int show_surface(const aclight::cli::ShowRequest& r) {
  auto s = aclight::decode_surface(r.bytes, r.id);
  if (!s) return aclight::cli::fail(s.error());
  const bool textured = s->textured();
  if (r.json) {
    Json j = aclight::cli::show_header(r);
    j["flags"] = s->type;
    j["texture"] = id_or_null(textured, s->texture_id);
    // A palette id of 0 names no palette (the usual value: the load uses the texture's own).
    j["palette"] = id_or_null(textured && s->palette_id != 0, s->palette_id);
    j["color"] = textured ? Json(nullptr) : Json(format_record_id(s->color));
    j["translucency"] = aclight::cli::json_float(s->translucency);
    j["luminosity"] = aclight::cli::json_float(s->luminosity);
    j["diffuse"] = aclight::cli::json_float(s->diffuse);
    j["flag_names"] = flag_names(s->type);
    return print(j);
  }
  std::cout << "surface " << format_record_id(r.id) << ": flags " << format_record_id(s->type)
            << " " << flag_names(s->type).dump() << "\n";
  if (textured) {
    std::cout << "  texture " << format_record_id(s->texture_id) << ", palette "
              << format_record_id(s->palette_id) << "\n";
  } else {
    std::cout << "  colour " << format_record_id(s->color) << "\n";
  }
  std::cout << "  translucency " << aclight::cli::json_float(s->translucency).dump()
            << ", luminosity " << aclight::cli::json_float(s->luminosity).dump() << ", diffuse "
            << aclight::cli::json_float(s->diffuse).dump() << "\n";
  return 0;
}

const aclight::cli::ShowRegistrar show_palette_reg{aclight::AssetType::kPalette, show_palette};
const aclight::cli::ShowRegistrar show_surface_texture_reg{aclight::AssetType::kSurfaceTexture,
                                                           show_surface_texture};
const aclight::cli::ShowRegistrar show_render_surface_reg{aclight::AssetType::kRenderSurface,
                                                          show_render_surface};
const aclight::cli::ShowRegistrar show_surface_reg{aclight::AssetType::kSurface, show_surface};

}  // namespace ACLIGHT_FILE_LOCAL
