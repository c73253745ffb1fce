// `aclight extract DAT ID -o FILE [--stored]`: one record's bytes (inflated unless --stored).
// `aclight extract DAT ID --png FILE [--clipmap] [--highres DAT]`: a render_surface, a
// surface_texture (its chosen level) or a surface decoded to an RGBA PNG (docs/assets.md).
// `aclight extract DAT --contact-sheet FILE [--sheet-tile PX] [--sheet-limit N]`: every texture.
#include <iostream>
#include <memory>
#include <optional>

#include "aclight/dat.hpp"
#include "aclight/file_io.hpp"
#include "aclight/image.hpp"
#include "aclight/record_id.hpp"
#include "command.hpp"
#include "texture_export.hpp"

inline namespace ACLIGHT_FILE_LOCAL {

struct Args {
  std::string path, id, out, png, sheet, highres;
  bool stored = false;
  bool clipmap = false;
  int sheet_tile = 128;
  std::size_t sheet_limit = 0;
};

int usage(const std::string& message) {
  std::cerr << "aclight: extract: " << message << "\n";
  return 2;
}

int run(const Args& a) {
  const int modes = !a.out.empty() + !a.png.empty() + !a.sheet.empty();
  if (modes != 1) return usage("give exactly one of -o FILE, --png FILE, --contact-sheet FILE");
  if (!a.sheet.empty() && !a.id.empty()) return usage("--contact-sheet takes no ID");
  if (a.sheet.empty() && a.id.empty()) return usage("ID is required with -o and --png");
  std::optional<std::uint32_t> id;
  if (!a.id.empty()) {
    id = aclight::parse_record_id(a.id);
    if (!id) return usage("ID \"" + a.id + "\" is not a 32-bit hex (0x...) or decimal id");
  }
  auto dat = aclight::DatFile::open(a.path);
  if (!dat) return aclight::cli::fail(dat.error());

  if (!a.out.empty()) {
    auto entry = dat->find(*id);
    if (!entry) return aclight::cli::fail(entry.error());
    auto bytes = a.stored ? dat->read_stored(*entry) : dat->read(*entry);
    if (!bytes) return aclight::cli::fail(bytes.error());
    aclight::Status s = aclight::write_file_atomic(a.out, *bytes);
    if (!s) return aclight::cli::fail(s.error());
    std::cerr << "aclight: wrote " << bytes->size() << " bytes of record "
              << aclight::format_record_id(*id) << " to " << a.out << "\n";
    return 0;
  }

  std::optional<aclight::DatFile> highres;
  if (!a.highres.empty()) {
    auto h = aclight::DatFile::open(a.highres);
    if (!h) return aclight::cli::fail(h.error());
    highres = std::move(*h);
  }
  const aclight::cli::TextureSources sources{*dat, highres ? &*highres : nullptr};
  if (!a.png.empty()) {
    aclight::cli::RecordImageOptions options;
    options.clipmap = a.clipmap;
    auto image = aclight::cli::record_image(sources, *id, options);
    if (!image) return aclight::cli::fail(image.error());
    aclight::Status s = aclight::write_png_rgba(a.png, *image);
    if (!s) return aclight::cli::fail(s.error());
    std::cerr << "aclight: wrote " << image->width << " x " << image->height << " PNG of record "
              << aclight::format_record_id(*id) << " to " << a.png << "\n";
    return 0;
  }
  std::size_t count = 0;
  auto sheet = aclight::cli::contact_sheet(sources, {a.sheet_tile, a.sheet_limit}, count);
  if (!sheet) return aclight::cli::fail(sheet.error());
  aclight::Status s = aclight::write_png_rgba(a.sheet, *sheet);
  if (!s) return aclight::cli::fail(s.error());
  std::cerr << "aclight: wrote a " << sheet->width << " x " << sheet->height << " sheet of "
            << count << " textures to " << a.sheet << "\n";
  return 0;
}

aclight::cli::CommandRegistrar reg{
    "extract", "write one record's bytes, or a texture as PNG, to a file", [](CLI::App& app) {
      auto a = std::make_shared<Args>();
      app.add_option("DAT", a->path, "a .dat file")->required();
      app.add_option("ID", a->id, "record id, 0x... hex or decimal");
      app.add_option("-o,--output", a->out, "write the record's bytes to this file");
      app.add_flag("--stored", a->stored, "with -o: the stored bytes, not inflated");
      app.add_option("--png", a->png,
                     "decode a render_surface, surface_texture or surface to this RGBA PNG");
      app.add_flag("--clipmap", a->clipmap,
                   "with --png: decode a render_surface/surface_texture as a clipmap surface "
                   "would (palette indices < 8 transparent, palette alpha kept)");
      app.add_option("--highres", a->highres,
                     "client_highres.dat: where render surfaces missing from DAT are looked up");
      app.add_option("--contact-sheet", a->sheet, "every texture of DAT on one labelled PNG");
      app.add_option("--sheet-tile", a->sheet_tile, "contact sheet tile size in pixels (128)");
      app.add_option("--sheet-limit", a->sheet_limit,
                     "contact sheet: only the first N textures (0: all)");
      return aclight::cli::Runner{[a] { return run(*a); }};
    }};

}  // namespace ACLIGHT_FILE_LOCAL
