// Synthetic terrain textures, alpha maps and road maps for a Region's TexMerge (docs/
// terrain-texture.md "Synthetic textures"): every SurfaceTexture the TexMerge names, as dat
// records, so the builtin landscape can be textured without any retail file. Not retail data:
// tileable noise over each terrain type's colour, and soft-edged masks of the shapes retail's maps
// have (a corner map dark in its NW corner, a side map dark along its west edge, road maps along
// their corners, side or diagonal).
#pragma once

#include <cstdint>
#include <vector>

#include "aclight/dat.hpp"
#include "aclight/export.hpp"
#include "aclight/terrain_desc.hpp"

namespace aclight {

// The RenderSurface id that holds the texels of a synthetic SurfaceTexture: 0x06000000 | the
// texture id's low 24 bits (0x05F00001 -> 0x06F00001).
ACLIGHT_API std::uint32_t synthetic_render_surface_id(std::uint32_t surface_texture_id);

// One SurfaceTexture (one level) and its RenderSurface per image the TexMerge names:
//  - each TMTerrainDesc's tex_gid: A8R8G8B8, base_tex_size / tex_tiling texels square (so the
//    tiled base covers the cell exactly, as Dereth's 2 x 512 = 1024), seamless when tiled, the
//    type's colour from `types` (the road, type 32, a grey-brown);
//  - each corner, side and road map: CUSTOM_LSCAPE_ALPHA, base_tex_size / 2 square (replicate
//    mode at full detail, as Dereth's 512 under 1024).
// Ids named twice are written once. `seed` varies the noise.
ACLIGHT_API std::vector<DatWriteRecord> synthetic_terrain_texture_records(
    const TexMerge& merge, const std::vector<TerrainType>& types, std::uint32_t seed = 1);

}  // namespace aclight
