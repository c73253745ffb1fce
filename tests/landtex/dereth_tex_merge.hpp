// Test fixture: Dereth's end-of-retail TexMerge as docs/terrain-texture.md "Region parts" lists it
// (maps and their codes in list order; 33 descriptors for types 0..32, tiling 2, road 0x05001458).
#pragma once

#include "aclight/terrain_desc.hpp"

namespace aclight::test {

inline TexMerge dereth_tex_merge() {
  TexMerge m;
  m.base_tex_size = 1024;
  for (std::uint32_t id : {0x05001371u, 0x0500143Eu, 0x0500143Fu, 0x05001440u}) {
    m.corner_terrain_maps.push_back({8, id});
  }
  m.side_terrain_maps.push_back({9, 0x05001441u});
  m.road_maps = {{9, 0x0500168Eu}, {10, 0x0500168Cu}, {8, 0x0500168Du}};
  for (std::uint32_t t = 0; t <= 32; ++t) {
    TMTerrainDesc d;
    d.terrain_type = t;
    // Published: the road texture and type 0's (shared by types 24 and 31); others made up.
    d.tex.tex_gid = t == 32                          ? 0x05001458u
                    : (t == 0 || t == 24 || t == 31) ? 0x0500145Cu
                                                     : 0x05001400u + t;
    d.tex.tex_tiling = 2;
    m.terrain_desc.push_back(d);
  }
  return m;
}

}  // namespace aclight::test
