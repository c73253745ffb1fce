// SurfaceTexture records (retail ImgTex::Serialize) and the level choice of
// ImgTex::GetSurfaceDID; docs/assets.md "SurfaceTexture".
#include <string>

#include "aclight/texture.hpp"
#include "assets/trailing_bytes.hpp"
#include "common/bytes.hpp"

namespace aclight {

Result<SurfaceTexture> decode_surface_texture(std::span<const std::uint8_t> record) {
  detail::ByteReader r(record, "surface texture");
  SurfaceTexture t;
  t.id = r.u32("id");
  t.data_category = r.u32("data_category");
  t.texture_type = r.u8("texture_type");
  const std::uint32_t n = r.count("num_levels", 4);
  if (r.failed()) return r.error();
  t.levels.resize(n);
  for (std::uint32_t i = 0; i < n; ++i) t.levels[i] = r.u32("levels");
  ACLIGHT_TRY(assets::reject_trailing_bytes(r));
  return t;
}

std::vector<std::uint8_t> encode_surface_texture(const SurfaceTexture& texture) {
  detail::ByteWriter w;
  w.u32(texture.id);
  w.u32(texture.data_category);
  // Retail always writes 2 here; the value read is kept so that records round-trip exactly.
  w.u8(texture.texture_type);
  w.u32(static_cast<std::uint32_t>(texture.levels.size()));
  for (std::uint32_t id : texture.levels) w.u32(id);
  return std::move(w.bytes());
}

Result<std::uint32_t> surface_texture_level(const SurfaceTexture& texture, bool drop_high_detail) {
  if (texture.levels.size() == 1) return texture.levels[0];
  if (texture.levels.size() == 2) return texture.levels[drop_high_detail ? 1 : 0];
  return Error{ErrorCode::kBadCount,
               "surface texture record " + format_record_id(texture.id) + " has " +
                   std::to_string(texture.levels.size()) +
                   " levels (count at byte offset 9); the client takes an image only from 1 or 2"};
}

}  // namespace aclight
