// Record pictures for `aclight extract --png` (see texture_export.hpp).
#include "texture_export.hpp"

#include "aclight/asset_type.hpp"
#include "aclight/palette.hpp"
#include "aclight/record_id.hpp"
#include "aclight/texture.hpp"

namespace aclight::cli {

RecordReader texture_reader(const TextureSources& sources) {
  const DatKind kind = dat_kind_of_data_set(sources.dat.header().data_set);
  return [&sources, kind](std::uint32_t id) -> Result<std::vector<std::uint8_t>> {
    auto bytes = sources.dat.read(id);
    if (!bytes && sources.highres && bytes.error().code == ErrorCode::kNotFound &&
        asset_type_of(id, kind) == AssetType::kRenderSurface) {
      return sources.highres->read(id);
    }
    return bytes;
  };
}

namespace {

// A RenderSurface through its default palette (indexed formats), as a surface of the given
// clipmap-ness would show it.
Result<RgbaImage> render_surface_image(const RecordReader& read, std::uint32_t id, bool clipmap) {
  ACLIGHT_TRY_ASSIGN(const std::vector<std::uint8_t> bytes, read(id));
  ACLIGHT_TRY_ASSIGN(const RenderSurface rs, decode_render_surface(bytes));
  TextureDecodeOptions options;
  options.clipmap = clipmap;
  if (!pixel_format_is_indexed(rs.format)) return decode_texture(rs, nullptr, options);
  auto palette_bytes = read(rs.default_palette_id);
  if (!palette_bytes) {
    return Error{palette_bytes.error().code, "render surface " + format_record_id(id) +
                                                 " needs palette " +
                                                 format_record_id(rs.default_palette_id) + ": " +
                                                 palette_bytes.error().message};
  }
  ACLIGHT_TRY_ASSIGN(const Palette palette, decode_palette(*palette_bytes));
  return decode_texture(rs, &palette, options);
}

RgbaImage fill(int size, const RgbaImage& pixel) {
  RgbaImage img;
  img.width = img.height = size;
  img.rgba.resize(static_cast<std::size_t>(size) * size * 4);
  for (std::size_t i = 0; i < img.rgba.size(); i += 4) {
    for (int c = 0; c < 4; ++c) img.rgba[i + c] = pixel.rgba[c];
  }
  return img;
}

}  // namespace

Result<RgbaImage> record_image(const TextureSources& sources, std::uint32_t id,
                               const RecordImageOptions& options) {
  const RecordReader read = texture_reader(sources);
  const AssetType type = asset_type_of(id, dat_kind_of_data_set(sources.dat.header().data_set));
  switch (type) {
    case AssetType::kRenderSurface:
      return render_surface_image(read, id, options.clipmap);
    case AssetType::kSurfaceTexture: {
      ACLIGHT_TRY_ASSIGN(const std::vector<std::uint8_t> bytes, read(id));
      ACLIGHT_TRY_ASSIGN(const SurfaceTexture st, decode_surface_texture(bytes));
      ACLIGHT_TRY_ASSIGN(const std::uint32_t level, surface_texture_level(st));
      return render_surface_image(read, level, options.clipmap);
    }
    case AssetType::kSurface: {
      ACLIGHT_TRY_ASSIGN(const std::vector<std::uint8_t> bytes, read(id));
      ACLIGHT_TRY_ASSIGN(const Surface surface, decode_surface(bytes, id));
      LoadedSurface loaded = load_surface(surface, read);
      if (loaded.texture_error) return *loaded.texture_error;
      if (loaded.textured) return std::move(loaded.image);
      return fill(options.swatch_size, loaded.image);
    }
    default:
      return Error{ErrorCode::kUnsupported,
                   sources.dat.path() + ": record " + format_record_id(id) + " is " +
                       (type == AssetType::kUnknown ? std::string("of no known type")
                                                    : std::string("a ") + asset_type_name(type)) +
                       ", not a render_surface, surface_texture or surface"};
  }
}

}  // namespace aclight::cli
