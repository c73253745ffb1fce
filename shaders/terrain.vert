#version 330 core
// Terrain: one vertex per landblock vertex, the block's own vertex normal (block edges see only
// their own side, CLandBlockStruct::calc_lighting (docs/lighting.md "retail-terrain")), drawn 0.01
// below its geometry (zFightTerrainAdjust, ACRender::landPolyDraw).
#include "lighting.glsl"
#include "vertex_common.glsl"

layout(location = 0) in vec3 a_position;  // world units, relative to the scene origin
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_albedo;    // normalised bytes

uniform mat4 u_view;
uniform mat4 u_proj;

void main() {
  vec3 drawn = vec3(a_position.xy, a_position.z - 0.01);
  acl_vertex(drawn, a_normal, a_albedo.rgb);
  gl_Position = u_proj * (u_view * vec4(drawn, 1.0));
}
