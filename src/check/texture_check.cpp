// The texture parts of a record's check (docs/check.md "What is checked"): a RenderSurface is
// decoded to RGBA through its default palette (decode_texture, as `aclight extract --png` shows
// it), and a textured Surface is resolved through its SurfaceTexture and RenderSurface as the
// retail client loads it (load_surface: CSurface::InitEnd, ImgTex::InitLoad). A record named but
// absent from the dat is a missing reference, not a failure: the high-res dat may hold it.
#include <string>

#include "aclight/record_id.hpp"
#include "check/record_check.hpp"

namespace aclight::check {

namespace {

// RenderSurface::Serialize: six u32 fields, the data, then the palette id (indexed formats).
constexpr std::uint64_t kRenderSurfaceDataOffset = 24;
// CSurface::Serialize: the u32 type, then orig_texture_id.
constexpr std::uint64_t kSurfaceTextureIdOffset = 4;

}  // namespace

void check_render_surface_pixels(std::uint32_t id, const RenderSurface& surface,
                                 const RecordReader& read, RecordOutcome& out) {
  const AssetType type = AssetType::kRenderSurface;
  Palette palette;
  const bool indexed = pixel_format_is_indexed(surface.format);
  if (indexed) {
    const std::uint64_t at = kRenderSurfaceDataOffset + surface.data.size();
    const std::string what = "render surface record " + format_record_id(id) +
                             ": its default palette " +
                             format_record_id(surface.default_palette_id) + " (at byte offset " +
                             std::to_string(at) + ")";
    auto bytes = read(surface.default_palette_id);
    if (!bytes) {
      if (bytes.error().code == ErrorCode::kNotFound) {
        out.missing = make_issue(id, type, DatCheckStage::kPixels,
                                 Error{ErrorCode::kNotFound, what + " is not in the dat"}, at);
        out.missing->reference = surface.default_palette_id;
        return;
      }
      out.failure = make_issue(
          id, type, DatCheckStage::kPixels,
          Error{bytes.error().code, what + " cannot be read: " + bytes.error().message}, at);
      return;
    }
    auto decoded = decode_palette(*bytes);
    if (!decoded) {
      out.failure = make_issue(
          id, type, DatCheckStage::kPixels,
          Error{decoded.error().code, what + " does not decode: " + decoded.error().message}, at);
      return;
    }
    palette = std::move(decoded).value();
  }
  auto image = decode_texture(surface, indexed ? &palette : nullptr);
  if (!image) out.failure = make_issue(id, type, DatCheckStage::kPixels, image.error());
}

void check_surface_texture_chain(std::uint32_t id, const Surface& surface, const RecordReader& read,
                                 RecordOutcome& out) {
  if (!surface.textured()) return;
  std::uint32_t not_found = 0;
  bool absent = false;
  const RecordReader tracking = [&](std::uint32_t ref) {
    auto r = read(ref);
    if (!r && r.error().code == ErrorCode::kNotFound) {
      not_found = ref;
      absent = true;
    }
    return r;
  };
  const LoadedSurface loaded = load_surface(surface, tracking);
  if (!loaded.texture_error) return;
  // load_surface's message starts "surface X (texture Y): "; say where the record names Y.
  std::string inner = loaded.texture_error->message;
  const std::string prefix = "surface " + format_record_id(surface.id) + " (texture " +
                             format_record_id(surface.texture_id) + "): ";
  if (inner.rfind(prefix, 0) == 0) inner.erase(0, prefix.size());
  const Error e{loaded.texture_error->code,
                "surface record " + format_record_id(id) + ": the texture " +
                    format_record_id(surface.texture_id) + " named at byte offset " +
                    std::to_string(kSurfaceTextureIdOffset) + " does not load: " + inner};
  const AssetType type = AssetType::kSurface;
  if (e.code == ErrorCode::kNotFound && absent) {
    out.missing = make_issue(id, type, DatCheckStage::kTexture, e, kSurfaceTextureIdOffset);
    out.missing->reference = not_found;
  } else {
    out.failure = make_issue(id, type, DatCheckStage::kTexture, e, kSurfaceTextureIdOffset);
  }
}

}  // namespace aclight::check
