// SoundDesc, SceneDesc and TerrainDesc (docs/terrain-texture.md "Region parts"). Field order
// follows CSoundDesc::UnPack, AmbientSTBDesc::UnPack, CSceneType::unpack, CRegionDesc::UnPack (the
// terrain types inline), LandSurf::UnPack, TexMerge::UnPack, TMTerrainDesc::UnPack and
// TerrainTex::UnPack. Every count is checked against the bytes left before anything is allocated.
#include <string>

#include "records/region_parts.hpp"

namespace aclight::records_detail {

namespace {

using detail::ByteReader;
using detail::ByteWriter;

constexpr std::size_t kAmbientSoundSize = 20;
constexpr std::size_t kMinStbDesc = 8;       // stb id, empty sound list
constexpr std::size_t kMinSceneType = 8;     // stb index, empty scene list
constexpr std::size_t kMinTerrainType = 12;  // empty PString (+pad), colour, empty list
constexpr std::size_t kAlphaMapSize = 8;
constexpr std::size_t kTmTerrainDescSize = 44;

template <class T>
std::uint32_t size32(const std::vector<T>& v) {
  return static_cast<std::uint32_t>(v.size());
}

void decode_alpha_maps(ByteReader& r, const char* field, std::vector<TerrainAlphaMap>& out) {
  out.resize(r.count(field, kAlphaMapSize));
  for (auto& m : out) {
    m.tcode = r.u32("terrain_alpha_map.tcode");
    m.texture_id = r.u32("terrain_alpha_map.texture_id");
  }
}

void decode_tex_merge(ByteReader& r, TexMerge& t) {
  t.base_tex_size = r.u32("tex_merge.base_tex_size");
  decode_alpha_maps(r, "tex_merge.corner_terrain_maps", t.corner_terrain_maps);
  decode_alpha_maps(r, "tex_merge.side_terrain_maps", t.side_terrain_maps);
  t.road_maps.resize(r.count("tex_merge.road_maps", kAlphaMapSize));
  for (auto& m : t.road_maps) {
    m.rcode = r.u32("road_alpha_map.rcode");
    m.texture_id = r.u32("road_alpha_map.texture_id");
  }
  t.terrain_desc.resize(r.count("tex_merge.terrain_desc", kTmTerrainDescSize));
  for (auto& d : t.terrain_desc) {
    d.terrain_type = r.u32("terrain_desc.terrain_type");
    TerrainTex& x = d.tex;
    x.tex_gid = r.u32("terrain_tex.tex_gid");
    x.tex_tiling = r.u32("terrain_tex.tex_tiling");
    x.max_vert_bright = r.u32("terrain_tex.max_vert_bright");
    x.min_vert_bright = r.u32("terrain_tex.min_vert_bright");
    x.max_vert_saturate = r.u32("terrain_tex.max_vert_saturate");
    x.min_vert_saturate = r.u32("terrain_tex.min_vert_saturate");
    x.max_vert_hue = r.u32("terrain_tex.max_vert_hue");
    x.min_vert_hue = r.u32("terrain_tex.min_vert_hue");
    x.detail_tex_tiling = r.u32("terrain_tex.detail_tex_tiling");
    x.detail_tex_gid = r.u32("terrain_tex.detail_tex_gid");
  }
}

void encode_alpha_maps(ByteWriter& w, const std::vector<TerrainAlphaMap>& maps) {
  w.u32(size32(maps));
  for (const auto& m : maps) {
    w.u32(m.tcode);
    w.u32(m.texture_id);
  }
}

}  // namespace

void decode_sound_desc(ByteReader& r, SoundDesc& s) {
  s.stb_desc.resize(r.count("sound.stb_desc", kMinStbDesc));
  for (auto& d : s.stb_desc) {
    d.stb_id = r.u32("stb_desc.stb_id");
    d.ambient_sounds.resize(r.count("stb_desc.ambient_sounds", kAmbientSoundSize));
    for (auto& a : d.ambient_sounds) {
      a.stype = r.u32("ambient_sound.stype");
      a.volume = r.f32("ambient_sound.volume");
      a.base_chance = r.f32("ambient_sound.base_chance");
      a.min_rate = r.f32("ambient_sound.min_rate");
      a.max_rate = r.f32("ambient_sound.max_rate");
    }
    if (r.failed()) return;
  }
}

void decode_scene_desc(ByteReader& r, SceneDesc& s) {
  s.scene_types.resize(r.count("scene.scene_types", kMinSceneType));
  for (auto& t : s.scene_types) {
    t.stb_index = r.u32("scene_type.stb_index");
    t.scenes.resize(r.count("scene_type.scenes", 4));
    for (auto& id : t.scenes) id = r.u32("scene_type.scenes");
    if (r.failed()) return;
  }
}

void decode_terrain_desc(ByteReader& r, TerrainDesc& t) {
  t.terrain_types.resize(r.count("terrain.terrain_types", kMinTerrainType));
  for (auto& tt : t.terrain_types) {
    tt.name = r.pstring("terrain_type.name");
    tt.color = r.u32("terrain_type.color");
    tt.scene_types.resize(r.count("terrain_type.scene_types", 4));
    for (auto& i : tt.scene_types) i = r.u32("terrain_type.scene_types");
    if (r.failed()) return;
  }
  const std::size_t selector_at = r.offset();
  t.land_surf.selector = r.u32("land_surf.selector");
  if (r.failed()) return;
  // LandSurf::UnPack reads a PalShift record for any non-zero selector; that legacy path is not
  // implemented (docs/terrain-texture.md "Region parts"), so its bytes cannot be walked.
  if (t.land_surf.selector != 0) {
    r.fail(ErrorCode::kUnsupported,
           "land_surf.selector at byte offset " + std::to_string(selector_at) + " is " +
               std::to_string(t.land_surf.selector) +
               ": a PalShift land surface (only TexMerge, selector 0, is supported)");
    return;
  }
  decode_tex_merge(r, t.land_surf.tex_merge);
}

void encode_sound_desc(ByteWriter& w, const SoundDesc& s) {
  w.u32(size32(s.stb_desc));
  for (const auto& d : s.stb_desc) {
    w.u32(d.stb_id);
    w.u32(size32(d.ambient_sounds));
    for (const auto& a : d.ambient_sounds) {
      w.u32(a.stype);
      w.f32(a.volume);
      w.f32(a.base_chance);
      w.f32(a.min_rate);
      w.f32(a.max_rate);
    }
  }
}

void encode_scene_desc(ByteWriter& w, const SceneDesc& s) {
  w.u32(size32(s.scene_types));
  for (const auto& t : s.scene_types) {
    w.u32(t.stb_index);
    w.u32(size32(t.scenes));
    for (std::uint32_t id : t.scenes) w.u32(id);
  }
}

void encode_terrain_desc(ByteWriter& w, const TerrainDesc& t) {
  w.u32(size32(t.terrain_types));
  for (const auto& tt : t.terrain_types) {
    w.pstring(tt.name);
    w.u32(tt.color);
    w.u32(size32(tt.scene_types));
    for (std::uint32_t i : tt.scene_types) w.u32(i);
  }
  w.u32(t.land_surf.selector);
  const TexMerge& m = t.land_surf.tex_merge;
  w.u32(m.base_tex_size);
  encode_alpha_maps(w, m.corner_terrain_maps);
  encode_alpha_maps(w, m.side_terrain_maps);
  w.u32(size32(m.road_maps));
  for (const auto& r : m.road_maps) {
    w.u32(r.rcode);
    w.u32(r.texture_id);
  }
  w.u32(size32(m.terrain_desc));
  for (const auto& d : m.terrain_desc) {
    const TerrainTex& x = d.tex;
    for (std::uint32_t v :
         {d.terrain_type, x.tex_gid, x.tex_tiling, x.max_vert_bright, x.min_vert_bright,
          x.max_vert_saturate, x.min_vert_saturate, x.max_vert_hue, x.min_vert_hue,
          x.detail_tex_tiling, x.detail_tex_gid}) {
      w.u32(v);
    }
  }
}

}  // namespace aclight::records_detail

namespace aclight {

Result<TerrainDesc> decode_terrain_desc(std::span<const std::uint8_t> bytes) {
  detail::ByteReader r(bytes, "terrain desc", 0);
  TerrainDesc t;
  records_detail::decode_terrain_desc(r, t);
  if (r.failed()) return r.error();
  if (r.remaining() != 0) {
    return Error{ErrorCode::kBadValue, r.what() + ": " + std::to_string(r.remaining()) +
                                           " bytes left over after the TexMerge at byte offset " +
                                           std::to_string(r.offset())};
  }
  return t;
}

std::vector<std::uint8_t> encode_terrain_desc(const TerrainDesc& desc) {
  detail::ByteWriter w;
  records_detail::encode_terrain_desc(w, desc);
  return std::move(w.bytes());
}

}  // namespace aclight
