// `aclight terrain-texture REGION (--landblock CELL.dat 0xXXYY --cell X,Y | --pcode 0x...)
//  [--json] [-o FILE.png] [--layers DIR] [--contact-sheet FILE]`: one land cell's retail terrain
// texture (docs/terrain-texture.md). Prints the palette code and the choices TexMerge makes
// (base, overlays with their alpha maps and rotations, road layers, the full-road and
// single-texture flags); -o writes the merged texture, --layers each stage of the merge, and
// --contact-sheet every distinct code of a landblock side by side. REGION is a portal dat (its
// 0x13000000 region and its textures are used), a region JSON or `builtin`; --portal names the
// dat the textures come from otherwise, and without one the synthetic textures
// (aclight/synthetic_terrain_textures.hpp) stand in. `--landblock builtin 0xXXYY` takes a block of
// the builtin landscape.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "aclight/builtin_terrain.hpp"
#include "aclight/dat.hpp"
#include "aclight/image.hpp"
#include "aclight/land_surf_cache.hpp"
#include "aclight/landblock.hpp"
#include "aclight/landtex.hpp"
#include "aclight/landtex_merge.hpp"
#include "aclight/load_region.hpp"
#include "aclight/record_id.hpp"
#include "aclight/synthetic_terrain_textures.hpp"
#include "command.hpp"

namespace aclight::cli {
inline namespace ACLIGHT_FILE_LOCAL {

struct Args {
  std::string region;
  bool lenient = false;
  std::vector<std::string> landblock;  // CELL.dat 0xXXYY
  std::string cell;                    // X,Y
  std::string pcode;
  bool json = false;
  std::string out;
  std::string layers;
  std::string contact_sheet;
  std::string mosaic;
  bool flat = false;
  std::string portal;
  std::string high_res;
  int detail = 0;
  int lod = 8;
  bool strict = false;
  bool high_detail = false;
  bool resampled = false;
  int tile = 128;
};

int usage(const std::string& why) {
  std::cerr << "aclight: terrain-texture: " << why << "\n";
  return 2;
}

bool is_dat(const std::string& path) {
  return path != "builtin" && std::filesystem::is_regular_file(path) && DatFile::open(path).ok();
}

// The record reader of the texture dat(s): the portal, then the high-res dat as a fallback; with
// no dat, the synthetic textures of the region's TexMerge.
Result<RecordReader> texture_reader(const Args& a, const Region& region) {
  std::string portal = a.portal;
  if (portal.empty() && is_dat(a.region)) portal = a.region;
  if (portal.empty()) {
    auto records = std::make_shared<std::map<std::uint32_t, std::vector<std::uint8_t>>>();
    for (DatWriteRecord& r : synthetic_terrain_texture_records(region.terrain->land_surf.tex_merge,
                                                               region.terrain->terrain_types)) {
      (*records)[r.id] = std::move(r.bytes);
    }
    return RecordReader([records](std::uint32_t id) -> Result<std::vector<std::uint8_t>> {
      auto it = records->find(id);
      if (it == records->end()) {
        return Error{ErrorCode::kNotFound,
                     "record " + format_record_id(id) + " is not among the synthetic textures"};
      }
      return it->second;
    });
  }
  ACLIGHT_TRY_ASSIGN(DatFile p, DatFile::open(portal));
  auto main = std::make_shared<DatFile>(std::move(p));
  std::shared_ptr<DatFile> high;
  if (!a.high_res.empty()) {
    ACLIGHT_TRY_ASSIGN(DatFile h, DatFile::open(a.high_res));
    high = std::make_shared<DatFile>(std::move(h));
  }
  return RecordReader([main, high](std::uint32_t id) -> Result<std::vector<std::uint8_t>> {
    auto r = main->read(id);
    if (!r && high) {
      if (auto h = high->read(id)) return h;
    }
    return r;
  });
}

Result<Landblock> read_landblock(const std::string& path, const std::string& xxyy,
                                 const Region& region) {
  const std::optional<std::uint32_t> v = parse_record_id(xxyy);
  if (!v || *v > 0xFFFFu) {
    return Error{ErrorCode::kParse, "landblock \"" + xxyy + "\" is not 0xXXYY"};
  }
  const std::uint32_t id = (*v << 16) | 0xFFFFu;
  if (path == "builtin") {
    ACLIGHT_TRY_ASSIGN(std::vector<Landblock> blocks,
                       builtin_terrain(builtin_terrain_area(), terrain_height_table(region)));
    for (const Landblock& b : blocks) {
      if (b.id == id) return b;
    }
    return Error{ErrorCode::kNotFound,
                 "landblock " + format_record_id(id) + " is not in the builtin landscape"};
  }
  ACLIGHT_TRY_ASSIGN(DatFile dat, DatFile::open(path));
  ACLIGHT_TRY_ASSIGN(std::vector<std::uint8_t> bytes, dat.read(id));
  return decode_landblock(bytes);
}

nlohmann::json choice_json(const CellTextureChoice& c) {
  nlohmann::json j;
  j["pcode"] = format_record_id(c.pcode);
  j["base"] = c.base;
  j["overlays"] = nlohmann::json::array();
  for (const auto& o : c.overlays) {
    j["overlays"].push_back({{"terrain", o.layer.terrain},
                             {"code", o.layer.code},
                             {"map", o.alpha.index},
                             {"rotation", o.alpha.rotation}});
  }
  j["roads"] = nlohmann::json::array();
  for (const auto& r : c.roads) {
    j["roads"].push_back(
        {{"code", r.code}, {"map", r.alpha.index}, {"rotation", r.alpha.rotation}});
  }
  j["full_road"] = c.full_road;
  j["single_texture"] = c.single_texture;
  return j;
}

void print_choice(const CellTextureChoice& c, const TexMerge& m, std::uint32_t n) {
  std::cout << "pcode " << format_record_id(c.pcode) << "  (" << n << " x " << n << " texels, "
            << (c.single_texture ? "single texture: WRAP" : "blended: CLAMP") << ")\n";
  const auto tex_id = [&](std::uint32_t t) {
    const TMTerrainDesc* d = terrain_tex(m, t);
    return d ? format_record_id(d->tex.tex_gid) : std::string("(none)");
  };
  std::cout << "  base     " << c.base << " " << terrain_type_name(c.base) << "  texture "
            << tex_id(c.base) << (c.full_road ? "  (full road)" : "") << "\n";
  for (const auto& o : c.overlays) {
    std::cout << "  overlay  " << o.layer.terrain << " " << terrain_type_name(o.layer.terrain)
              << " code " << o.layer.code << "  texture " << tex_id(o.layer.terrain) << "  "
              << (o.alpha.side ? "side" : "corner") << " map " << o.alpha.index << " ("
              << format_record_id(o.alpha.texture_id) << ") rotation " << o.alpha.rotation << "\n";
  }
  for (const auto& r : c.roads) {
    std::cout << "  road     code " << r.code << "  road map " << r.alpha.index << " ("
              << format_record_id(r.alpha.texture_id) << ") rotation " << r.alpha.rotation << "\n";
  }
  for (std::uint32_t code : c.skipped_road_codes) {
    std::cout << "  road     code " << code << "  no road map matches: layer skipped\n";
  }
  if (c.error) std::cout << "  failed   " << c.error->message << "\n";
}

// Nearest-neighbour scale of a square image to side x side.
void blit(RgbaImage& sheet, int ox, int oy, const RgbaImage& img, int side) {
  for (int y = 0; y < side; ++y) {
    const int sy = y * img.height / side;
    for (int x = 0; x < side; ++x) {
      const int sx = x * img.width / side;
      const std::uint8_t* s = img.rgba.data() + (static_cast<std::size_t>(sy) * img.width + sx) * 4;
      std::uint8_t* d =
          sheet.rgba.data() + (static_cast<std::size_t>(oy + y) * sheet.width + ox + x) * 4;
      std::copy(s, s + 4, d);
    }
  }
}

int run(const Args& a) {
  const bool by_cell = !a.landblock.empty();
  if (by_cell && a.landblock.size() != 2) return usage("--landblock takes CELL.dat 0xXXYY");
  if (!a.pcode.empty() && by_cell) return usage("give --pcode or --landblock, not both");
  if (a.pcode.empty() && !by_cell)
    return usage("give --pcode 0x... or --landblock CELL.dat 0xXXYY");
  if (by_cell && a.cell.empty() && a.contact_sheet.empty() && a.mosaic.empty()) {
    return usage("--landblock needs --cell X,Y, --contact-sheet FILE or --mosaic FILE");
  }
  if (!a.mosaic.empty() && !by_cell) return usage("--mosaic needs --landblock");
  if (!a.contact_sheet.empty() && !by_cell) return usage("--contact-sheet needs --landblock");
  if (a.lod != 1 && a.lod != 2 && a.lod != 4 && a.lod != 8) {
    return usage("--lod is the cells per block side: 8, 4, 2 or 1");
  }
  if (a.detail < 0 || a.detail > 4) return usage("--detail is 0..4 (LandscapeTextureDetail)");
  if (a.tile < 8 || a.tile > 1024) return usage("--tile is 8..1024 pixels");

  auto region = load_region(a.region, aclight::RegionJsonOptions{a.lenient});
  if (!region) return fail(region.error());
  if (!region->terrain) {
    return fail(a.region + ": the region has no TerrainDesc (no terrain texturing)");
  }
  const TexMerge& merge = region->terrain->land_surf.tex_merge;

  std::optional<Landblock> block;
  if (by_cell) {
    auto b = read_landblock(a.landblock[0], a.landblock[1], *region);
    if (!b) return fail(b.error());
    block = *b;
  }
  std::uint32_t pcode = 0;
  if (!a.pcode.empty()) {
    const std::optional<std::uint32_t> v = parse_record_id(a.pcode);
    if (!v) return usage("--pcode \"" + a.pcode + "\" is not a number");
    pcode = *v;
  } else if (!a.cell.empty()) {
    int x = -1, y = -1;
    char comma = 0;
    std::istringstream in(a.cell);
    if (!(in >> x >> comma >> y) || comma != ',' || x < 0 || y < 0 || x >= a.lod || y >= a.lod) {
      return usage("--cell is X,Y with 0 <= X, Y < " + std::to_string(a.lod) +
                   " (X east, Y north)");
    }
    pcode = palette_code(*block, x, y, a.lod);
  }

  MergeOptions mo;
  mo.detail.landscape_texture_detail = a.detail;
  mo.strict = a.strict;
  mo.literal_reduced_detail = !a.resampled;
  const bool need_images =
      !a.out.empty() || !a.layers.empty() || !a.contact_sheet.empty() || !a.mosaic.empty();
  std::shared_ptr<TerrainImageSource> images;
  if (need_images) {
    auto reader = texture_reader(a, *region);
    if (!reader) return fail(reader.error());
    images = std::make_shared<DatTerrainImages>(*reader, DatTerrainImageOptions{!a.high_detail});
  }

  if (!a.mosaic.empty()) {
    // The block seen from above, north up: cell (x, y) at column x, row lod - 1 - y, each cell
    // its cached surface (one per distinct pcode, LandSurf::SelectTerrain).
    LandSurfCache cache(TexMerger(merge, images, mo));
    RgbaImage pic;
    pic.width = pic.height = a.lod * a.tile;
    pic.rgba.assign(static_cast<std::size_t>(pic.width) * pic.height * 4, 255);
    // --flat: what aclight drew before terrain textures, each vertex its type's colour
    // (TerrainType::color), interpolated across the cell.
    for (int x = 0; x < a.lod && a.flat; ++x) {
      for (int y = 0; y < a.lod; ++y) {
        const PcodeFields f = pcode_fields(palette_code(*block, x, y, a.lod));
        const auto colour = [&](int corner, int shift) {
          const std::uint32_t t = f.type[corner];
          const std::uint32_t c = t < region->terrain->terrain_types.size()
                                      ? region->terrain->terrain_types[t].color
                                      : 0xFF808080u;
          return static_cast<double>((c >> shift) & 0xFF);
        };
        for (int py = 0; py < a.tile; ++py) {
          const double v = (py + 0.5) / a.tile;  // 0 = north
          for (int px = 0; px < a.tile; ++px) {
            const double u = (px + 0.5) / a.tile;
            std::uint8_t* d = pic.rgba.data() +
                              (static_cast<std::size_t>((a.lod - 1 - y) * a.tile + py) * pic.width +
                               x * a.tile + px) *
                                  4;
            for (int k = 0; k < 3; ++k) {
              const int shift = 16 - 8 * k;  // R, G, B of 0xAARRGGBB
              const double south = colour(0, shift) * (1 - u) + colour(1, shift) * u;
              const double north = colour(3, shift) * (1 - u) + colour(2, shift) * u;
              d[k] = static_cast<std::uint8_t>(std::lround(north * (1 - v) + south * v));
            }
          }
        }
      }
    }
    for (int x = 0; x < a.lod && !a.flat; ++x) {
      for (int y = 0; y < a.lod; ++y) {
        auto s = cache.acquire(palette_code(*block, x, y, a.lod));
        if (!s) return fail(s.error());
        if ((*s)->error) std::cerr << "aclight: " << (*s)->error->message << "\n";
        if ((*s)->mips.empty()) continue;  // a failed build draws white
        blit(pic, x * a.tile, (a.lod - 1 - y) * a.tile, (*s)->mips[0], a.tile);
      }
    }
    Status st = write_png_rgba(a.mosaic, pic);
    if (!st) return fail(st.error());
    const LandSurfCacheStats cs = cache.stats();
    std::cerr << "aclight: wrote " << a.mosaic << " (" << a.lod * a.lod << " cells, " << cs.builds
              << " textures built, " << cs.hits << " shared)\n";
    if (a.cell.empty() && a.contact_sheet.empty()) return 0;
  }

  if (!a.contact_sheet.empty()) {
    std::map<std::uint32_t, int> cells;  // distinct codes, in code order, with their counts
    for (int x = 0; x < a.lod; ++x) {
      for (int y = 0; y < a.lod; ++y) ++cells[palette_code(*block, x, y, a.lod)];
    }
    const int count = static_cast<int>(cells.size());
    const int cols = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(count))));
    const int rows = (count + cols - 1) / cols;
    const int gap = 4;
    RgbaImage sheet;
    sheet.width = cols * (a.tile + gap) + gap;
    sheet.height = rows * (a.tile + gap) + gap;
    sheet.rgba.assign(static_cast<std::size_t>(sheet.width) * sheet.height * 4, 40);
    for (std::size_t i = 3; i < sheet.rgba.size(); i += 4) sheet.rgba[i] = 255;
    TexMerger merger(merge, images, mo);
    nlohmann::json list = nlohmann::json::array();
    int i = 0;
    for (auto [code, n] : cells) {
      auto t = merger.build(code);
      RgbaImage tile;
      if (t) {
        tile = t->image;
      } else {  // retail draws a failed surface white (the bare vertex colour)
        std::cerr << "aclight: " << t.error().message << "\n";
        tile.width = tile.height = 1;
        tile.rgba = {255, 255, 255, 255};
      }
      blit(sheet, gap + (i % cols) * (a.tile + gap), gap + (i / cols) * (a.tile + gap), tile,
           a.tile);
      if (!a.json) {
        std::cout << i << "  " << format_record_id(code) << "  " << n << " cells"
                  << (t ? "" : "  (build failed)") << "\n";
      }
      list.push_back({{"pcode", format_record_id(code)}, {"cells", n}, {"built", t.ok()}});
      ++i;
    }
    Status s = write_png_rgba(a.contact_sheet, sheet);
    if (!s) return fail(s.error());
    if (a.json) {
      std::cout << nlohmann::json{{"contact_sheet", a.contact_sheet}, {"codes", list}}.dump(1)
                << "\n";
    } else {
      std::cerr << "aclight: wrote " << a.contact_sheet << " (" << count << " codes)\n";
    }
    if (a.cell.empty()) return 0;
  }

  const CellTextureChoice choice = choose_cell_texture(merge, pcode);
  const std::uint32_t n = cell_texture_size(merge.base_tex_size, pcode, mo.detail);
  if (a.json) {
    std::cout << choice_json(choice).dump(1) << "\n";
  } else if (a.contact_sheet.empty()) {
    print_choice(choice, merge, n);
  }
  if (!a.out.empty() || !a.layers.empty()) {
    if (!a.layers.empty()) {
      std::error_code ec;
      std::filesystem::create_directories(a.layers, ec);
      if (ec) return fail(a.layers + ": " + ec.message());
      mo.on_layer = [&](const std::string& name, const RgbaImage& img) {
        std::string file = name;
        std::replace(file.begin(), file.end(), ' ', '_');
        const std::string path = (std::filesystem::path(a.layers) / (file + ".png")).string();
        if (Status s = write_png_rgba(path, img); !s) {
          std::cerr << "aclight: " << s.error().message << "\n";
        }
      };
    }
    std::vector<RgbaImage> stages;
    if (!a.layers.empty()) {
      mo.on_layer = [&, write = mo.on_layer](const std::string& name, const RgbaImage& img) {
        write(name, img);
        stages.push_back(img);
      };
    }
    TexMerger merger(merge, images, mo);
    auto t = merger.build(pcode);
    if (!t) return fail(t.error());
    if (!stages.empty()) {  // all stages side by side: strip.png
      const int gap = 4, side = static_cast<int>(t->size);
      RgbaImage strip;
      strip.width = static_cast<int>(stages.size()) * (side + gap) - gap;
      strip.height = side;
      strip.rgba.assign(static_cast<std::size_t>(strip.width) * side * 4, 255);
      for (std::size_t i = 0; i < stages.size(); ++i) {
        blit(strip, static_cast<int>(i) * (side + gap), 0, stages[i], side);
      }
      const std::string path = (std::filesystem::path(a.layers) / "strip.png").string();
      if (Status s = write_png_rgba(path, strip); !s) return fail(s.error());
    }
    for (const std::string& s : t->skipped) std::cerr << "aclight: skipped " << s << "\n";
    if (!a.out.empty()) {
      Status s = write_png_rgba(a.out, t->image);
      if (!s) return fail(s.error());
      if (!a.json)
        std::cerr << "aclight: wrote " << a.out << " (" << t->size << " x " << t->size << ")\n";
    }
  }
  return choice.error ? 1 : 0;
}

CommandRegistrar reg{
    "terrain-texture", "one land cell's retail terrain texture: choices, PNG, contact sheet",
    [](CLI::App& app) {
      auto a = std::make_shared<Args>();
      app.add_option("REGION", a->region, "client_portal.dat, region JSON, or builtin")->required();
      app.add_flag("--lenient", a->lenient,
                   "region JSON: missing keys take their defaults, unknown keys are ignored");
      app.add_option("--landblock", a->landblock,
                     "CELL.dat 0xXXYY: the landblock of the cell (CELL.dat may be builtin)")
          ->expected(2);
      app.add_option("--cell", a->cell, "X,Y: the cell (X east, Y north, 0..7)");
      app.add_option("--pcode", a->pcode, "a palette code instead of a cell (0x...)");
      app.add_flag("--json", a->json, "print the choices as JSON");
      app.add_option("-o,--output", a->out, "write the merged texture (PNG)");
      app.add_option("--layers", a->layers, "write each stage of the merge to DIR (PNG)");
      app.add_option("--contact-sheet", a->contact_sheet,
                     "every distinct code of the landblock on one PNG");
      app.add_option("--mosaic", a->mosaic,
                     "the whole landblock from above, north up, one texture per cell (PNG)");
      app.add_flag("--flat", a->flat, "--mosaic with the type colours instead of the textures");
      app.add_option("--portal", a->portal, "the dat the textures come from (default: REGION)");
      app.add_option("--high-res", a->high_res, "client_highres.dat, read where the portal lacks");
      app.add_option("--detail", a->detail, "Render.LandscapeTextureDetail 0..4")
          ->capture_default_str();
      app.add_option("--lod", a->lod, "cells per block side: 8 (full), 4, 2 or 1 (LOD rings)")
          ->capture_default_str();
      app.add_flag("--strict", a->strict, "fail when a layer's image is missing (retail skips)");
      app.add_flag("--high-detail", a->high_detail, "read level [0] of two-level textures");
      app.add_flag("--resampled-lod", a->resampled,
                   "below full detail, filter the full composite down (not retail's walks)");
      app.add_option("--tile", a->tile, "contact sheet tile size in pixels")->capture_default_str();
      return Runner{[a] { return run(*a); }};
    }};

}  // namespace ACLIGHT_FILE_LOCAL
}  // namespace aclight::cli
