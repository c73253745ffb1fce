#version 410 core
// Terrain: four vertices per cell (one UV square per cell, CLandBlockStruct::land_uvs: SW (0,1),
// SE (1,1), NE (1,0), NW (0,0); docs/terrain-texture.md "Drawing"), the block's own vertex normal
// (block edges see only their own side, CLandBlockStruct::calc_lighting (docs/lighting.md
// "retail-terrain")), drawn 0.01 below its geometry (zFightTerrainAdjust, ACRender::landPolyDraw).
#include "lighting.glsl"
#include "vertex_common.glsl"

layout(location = 0) in vec3 a_position;  // world units, relative to the scene origin
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_albedo;    // normalised bytes
layout(location = 3) in vec3 a_land_uv;   // u, v, texture layer of the cell

uniform mat4 u_view;
uniform mat4 u_proj;
layout(location = 7) out vec3 v_land_uv;

void main() {
  vec3 drawn = vec3(a_position.xy, a_position.z - 0.01);
  acl_vertex(drawn, a_normal, a_albedo.rgb);
  v_land_uv = a_land_uv;
  gl_Position = u_proj * (u_view * vec4(drawn, 1.0));
}
