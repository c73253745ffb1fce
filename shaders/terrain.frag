#version 410 core
// Terrain: the cell's TexMerge texture (one layer of an array texture per palette code, WRAP or
// CLAMP by the array, docs/terrain-texture.md "Drawing") MODULATE the vertex colour, or the flat
// albedo when untextured.
#include "lighting.glsl"
#include "surface.glsl"

uniform bool u_textured;
uniform sampler2DArray u_land;
layout(location = 7) in vec3 v_land_uv;  // u, v within the cell, and the layer

void main() { acl_surface_modulated(u_textured ? texture(u_land, v_land_uv).rgb : vec3(1.0)); }
