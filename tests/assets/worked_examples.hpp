// Test data: the worked examples of docs/assets.md for the geometry records, typed in row by
// row from their tables (offsets in the comments), never produced by the encoders.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "assets/spec_bytes.hpp"

namespace aclight::test {

// The 205-byte worked example: 1 surface, 3 vertices, 1 triangle, drawing only, typed in row by
// row from the table.
inline std::vector<std::uint8_t> gfxobj_worked_example() {
  return hex(
      "01 00 00 01 "                                      // 0x000 Id 0x01000001
      "02 00 00 00 "                                      // 0x004 flags HasDrawing
      "01 "                                               // 0x008 num_surfaces 1
      "01 00 00 08 "                                      // 0x009 surface 0x08000001
      "01 00 00 00 "                                      // 0x00D vertex_type 1
      "03 00 00 00 "                                      // 0x011 3 vertices
      "00 00 01 00 "                                      // 0x015 v0 id 0, 1 uv
      "00*12 "                                            // 0x019 position (0, 0, 0)
      "00 00 00 00 00 00 00 00 00 00 80 3F "              // 0x025 normal (0, 0, 1)
      "00*8 "                                             // 0x031 uv (0, 0)
      "01 00 01 00 "                                      // 0x039 v1
      "00 00 80 3F 00 00 00 00 00 00 00 00 "              // 0x03D (1, 0, 0)
      "00 00 00 00 00 00 00 00 00 00 80 3F "              // 0x049 normal
      "00 00 80 3F 00 00 00 00 "                          // 0x055 uv (1, 0)
      "02 00 01 00 "                                      // 0x05D v2
      "00 00 00 00 00 00 80 3F 00 00 00 00 "              // 0x061 (0, 1, 0)
      "00 00 00 00 00 00 00 00 00 00 80 3F "              // 0x06D normal
      "00 00 00 00 00 00 80 3F "                          // 0x079 uv (0, 1)
      "00 00 80 3E 00 00 80 3E 00 00 00 00 "              // 0x081 sort_center (0.25, 0.25, 0)
      "01 "                                               // 0x08D 1 polygon
      "00 00 03 00 "                                      // 0x08E id 0, 3 pts, stippling 0
      "00 00 00 00 "                                      // 0x092 sides_type 0
      "00 00 FF FF "                                      // 0x096 pos 0, neg -1
      "00 00 01 00 02 00 "                                // 0x09A vertex ids
      "00 00 00 "                                         // 0x0A0 pos uv indices
      "4C 4F 50 42 "                                      // 0x0A3 BPOL
      "00 00 00 00 00 00 00 00 00 00 80 3F 00 00 00 00 "  // 0x0A7 plane (0, 0, 1), 0
      "00 00 00 3F 00 00 00 3F 00 00 00 00 F3 04 35 3F "  // 0x0B7 sphere
      "01 00 00 00 00 00");                               // 0x0C7 1 poly ref: 0
}

// The 192-byte worked example: 1 part, 1 placement, 1 light.
inline std::vector<std::uint8_t> setup_worked_example() {
  return hex(
      "01 00 00 02 "                                            // 0x000 Id 0x02000001
      "00 00 00 00 "                                            // 0x004 flags 0
      "01 00 00 00 01 00 00 01 "                                // 0x008 1 part: 0x01000001
      "00 00 00 00 00 00 00 00 "                                // 0x010 no holding/connection
      "01 00 00 00 00 00 00 00 "                                // 0x018 1 placement, key 0
      "00*12 00 00 80 3F 00*12 "                                // 0x020 part 0 frame
      "00 00 00 00 "                                            // 0x03C no hooks
      "00 00 00 00 00 00 00 00 "                                // 0x040 no cyl/spheres
      "00 00 80 3F 00 00 00 3F 00 00 00 00 00 00 00 00 "        // 0x048 height 1, radius 0.5
      "00 00 00 00 00 00 00 00 00 00 00 3F 00 00 00 3F "        // 0x058 sorting sphere
      "00 00 00 00 00 00 00 00 00 00 00 3F 00 00 00 3F "        // 0x068 selection sphere
      "01 00 00 00 "                                            // 0x078 1 light
      "00 00 00 00 "                                            // 0x07C key/type 0
      "00 00 00 00 00 00 00 00 00 00 80 3F 00 00 80 3F 00*12 "  // 0x080 frame (0, 0, 1)
      "00 C8 FA FF "                                            // 0x09C colour 0xFFFAC800
      "00 00 C8 42 00 00 A0 40 00 00 00 00 "                    // 0x0A0 100, 5, 0
      "00*20");                                                 // 0x0AC five DIDs
}

// The 428-byte worked example: one cell struct with a floor, a portal and all three trees. The
// table gives every vertex one UV set but not its value; (0, 0) is used.
inline std::vector<std::uint8_t> environment_worked_example() {
  const std::string normal_uv = "00 00 00 00 00 00 00 00 00 00 80 3F 00*8 ";  // (0, 0, 1), uv 0
  return hex(
      "01 00 00 0D "                          // 0x000 Id 0x0D000001
      "01 00 00 00 "                          // 0x004 1 cell struct
      "00 00 00 00 "                          // 0x008 cellstruct_id 0
      "02 00 00 00 01 00 00 00 01 00 00 00 "  // 0x00C 2 polys, 1 phys, 1 portal
      "01 00 00 00 06 00 00 00 "              // 0x018 type 1, 6 vertices
      "00 00 01 00 00*12 " +
      normal_uv +                                                       // 0x020 v0 (0, 0, 0)
      "01 00 01 00 00 00 20 41 00 00 00 00 00 00 00 00 " + normal_uv +  // 0x044 v1 (10, 0, 0)
      "02 00 01 00 00 00 20 41 00 00 20 41 00 00 00 00 " + normal_uv +  // v2 (10, 10, 0)
      "03 00 01 00 00 00 00 00 00 00 20 41 00 00 00 00 " + normal_uv +  // v3 (0, 10, 0)
      "04 00 01 00 00 00 20 41 00 00 00 00 00 00 40 40 " + normal_uv +  // v4 (10, 0, 3)
      "05 00 01 00 00 00 20 41 00 00 20 41 00 00 40 40 " + normal_uv +  // 0x0D4 v5 (10, 10, 3)
      "00 00 04 00 00 00 00 00 00 00 FF FF "                            // 0x0F8 poly 0
      "00 00 01 00 02 00 03 00 00 00 00 00 "                            // 0x104 ids 0-3, uv 0 0 0 0
      "01 00 04 04 00 00 00 00 00 00 FF FF "                            // 0x110 poly 1, stippling 4
      "01 00 02 00 05 00 04 00 "                                        // 0x11C ids 1, 2, 5, 4
      "01 00 "                                                          // 0x124 portals[0] = 1
      "00 00 "                                                          // 0x126 align
      "46 41 45 4C 00 00 00 00 "                                        // 0x128 cell BSP: LEAF 0
      "00 00 04 04 00 00 00 00 FF FF FF FF 00 00 01 00 02 00 03 00 "    // 0x130 physics poly 0
      "46 41 45 4C 00 00 00 00 01 00 00 00 "              // 0x144 physics LEAF 0, solid
      "00 00 A0 40 00 00 A0 40 00 00 00 00 30 46 E2 40 "  // 0x150 sphere
      "01 00 00 00 00 00 "                                // 0x160 1 ref: 0
      "01 00 00 00 "                                      // 0x166 has_drawing_bsp 1
      "54 52 4F 50 "                                      // 0x16A PORT
      "00 00 80 3F 00 00 00 00 00 00 00 00 00 00 20 C1 "  // 0x16E plane x = 10
      "46 41 45 4C 01 00 00 00 "                          // 0x17E pos LEAF 1
      "46 41 45 4C 00 00 00 00 "                          // 0x186 neg LEAF 0
      "00 00 A0 40 00 00 A0 40 00 00 C0 3F 00 00 F0 40 "  // 0x18E sphere r 7.5
      "01 00 00 00 01 00 00 00 "                          // 0x19E 1 poly, 1 portal
      "00 00 "                                            // 0x1A6 poly ref 0
      "01 00 00 00");                                     // 0x1A8 portal ref (1, 0)
}

// The 86-byte worked example: one surface, no portals, one static object.
inline std::vector<std::uint8_t> env_cell_worked_example() {
  return hex(
      "00 01 B4 A9 "                          // 0x00 Id 0xA9B40100
      "02 00 00 00 "                          // 0x04 HasStaticObjects
      "00 01 B4 A9 "                          // 0x08 cell_id
      "01 00 00 00 "                          // 0x0C 1 surface, 0 portals, 0 visible
      "32 00 "                                // 0x10 surface 0x0032
      "01 00 00 00 "                          // 0x12 environment 1, cellstruct 0
      "00 00 20 41 00 00 A0 41 00 00 00 00 "  // 0x16 origin (10, 20, 0)
      "00 00 80 3F 00*12 "                    // 0x22 quaternion (1, 0, 0, 0)
      "01 00 00 00 "                          // 0x32 1 static object
      "01 00 00 02 "                          // 0x36 0x02000001
      "00 00 40 41 00 00 B0 41 00 00 00 3F "  // 0x3A origin (12, 22, 0.5)
      "00 00 80 3F 00*12");                   // 0x46 quaternion
}

// The 112-byte worked example: one object, one building with one portal, one restriction.
inline std::vector<std::uint8_t> landblock_info_worked_example() {
  return hex(
      "FE FF B4 A9 "                          // 0x00 Id 0xA9B4FFFE
      "01 00 00 00 "                          // 0x04 num_cells 1
      "01 00 00 00 "                          // 0x08 1 object
      "01 00 00 01 "                          // 0x0C 0x01000001
      "00 00 C0 42 00 00 C0 42 00 00 20 42 "  // 0x10 origin (96, 96, 40)
      "00 00 80 3F 00*12 "                    // 0x1C quaternion
      "01 00 01 00 "                          // 0x2C 1 building, pack_mask 1
      "02 00 00 01 "                          // 0x30 model 0x01000002
      "00 00 C8 42 00 00 C8 42 00 00 20 42 "  // 0x34 origin (100, 100, 40)
      "00 00 80 3F 00*12 "                    // 0x40 quaternion
      "00 00 00 00 01 00 00 00 "              // 0x50 num_leaves 0, 1 portal
      "01 00 00 01 00 00 01 00 "              // 0x58 exact match, cell 0x100, portal 0, 1 stab
      "00 01 00 00 "                          // 0x60 stab 0x0100, 2 pad bytes
      "01 00 08 00 "                          // 0x64 1 restriction, 8 buckets
      "00 01 B4 A9 01 00 00 7F");             // 0x68 0xA9B40100 -> 0x7F000001
}

}  // namespace aclight::test
