// Surface records (CSurface::Serialize: no id field, the type decides between a texture and a
// colour) and the retail flag names; docs/assets.md "Surface".
#include "aclight/surface.hpp"
#include "assets/trailing_bytes.hpp"
#include "common/bytes.hpp"

namespace aclight {

Result<Surface> decode_surface(std::span<const std::uint8_t> record, std::uint32_t id) {
  detail::ByteReader r(record, "surface", id);
  Surface s;
  s.id = id;
  s.type = r.u32("type");
  if (s.textured()) {
    s.texture_id = r.u32("orig_texture_id");
    s.palette_id = r.u32("orig_palette_id");
  } else {
    s.color = r.u32("color_value");
  }
  s.translucency = r.f32("translucency");
  s.luminosity = r.f32("luminosity");
  s.diffuse = r.f32("diffuse");
  ACLIGHT_TRY(assets::reject_trailing_bytes(r));
  return s;
}

std::vector<std::uint8_t> encode_surface(const Surface& surface) {
  detail::ByteWriter w;
  w.u32(surface.type);
  if (surface.textured()) {
    w.u32(surface.texture_id);
    w.u32(surface.palette_id);
  } else {
    w.u32(surface.color);
  }
  w.f32(surface.translucency);
  w.f32(surface.luminosity);
  w.f32(surface.diffuse);
  return std::move(w.bytes());
}

const char* surface_flag_name(std::uint32_t flag) {
  switch (flag) {
    case kSurfaceBase1Solid:
      return "BASE1_SOLID";
    case kSurfaceBase1Image:
      return "BASE1_IMAGE";
    case kSurfaceBase1ClipMap:
      return "BASE1_CLIPMAP";
    case kSurfaceTranslucent:
      return "TRANSLUCENT";
    case kSurfaceDiffuse:
      return "DIFFUSE";
    case kSurfaceLuminous:
      return "LUMINOUS";
    case kSurfaceAlpha:
      return "ALPHA";
    case kSurfaceInvAlpha:
      return "INVALPHA";
    case kSurfaceAdditive:
      return "ADDITIVE";
    case kSurfaceDetail:
      return "DETAIL";
    case kSurfaceGouraud:
      return "GOURAUD";
    case kSurfaceStippled:
      return "STIPPLED";
    case kSurfacePerspective:
      return "PERSPECTIVE";
    default:
      return nullptr;
  }
}

}  // namespace aclight
