// Decoders and encoders of the Region parts after SkyDesc (SoundDesc, SceneDesc, TerrainDesc),
// shared by the Region codec and the standalone TerrainDesc codec (docs/terrain-texture.md
// "Region parts"). The decoders stop at the first failure recorded in the reader.
#pragma once

#include "aclight/region_sound_scene.hpp"
#include "aclight/terrain_desc.hpp"
#include "common/bytes.hpp"

namespace aclight::records_detail {

void decode_sound_desc(detail::ByteReader& r, SoundDesc& s);
void decode_scene_desc(detail::ByteReader& r, SceneDesc& s);
void decode_terrain_desc(detail::ByteReader& r, TerrainDesc& t);

void encode_sound_desc(detail::ByteWriter& w, const SoundDesc& s);
void encode_scene_desc(detail::ByteWriter& w, const SceneDesc& s);
void encode_terrain_desc(detail::ByteWriter& w, const TerrainDesc& t);

}  // namespace aclight::records_detail
