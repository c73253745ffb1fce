#version 410 core
// Interiors (issue 12): env-cell walls with their baked static-light colour as the emissive
// (u_baked = true) and objects indoors with their material (u_baked = false), both lit by the
// device's hardware lights and D3DRS_AMBIENT (d3d_lighting.glsl), per vertex as D3D9 fixed
// function does. The normal is used as given unless u_transform_normals is set (then
// transformed; acl_d3d_lighting normalises it, NORMALIZENORMALS = 1).
#include "d3d_lighting.glsl"

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_baked;  // the baked colour, RGBA8 normalised (cells)
layout(location = 3) in vec2 a_uv;     // texture coordinates (textured draws)

uniform mat4 u_model;
uniform mat3 u_normal_matrix;
uniform bool u_transform_normals;
uniform mat4 u_view;
uniform mat4 u_proj;
uniform bool u_baked;
uniform vec3 u_material_diffuse;
uniform vec3 u_material_ambient;
uniform vec3 u_material_emissive;

// the lit colour (what the transform-feedback parity tests capture)
layout(location = 8) out vec3 v_d3d;
layout(location = 0) out vec3 v_color;  // interpolated across the triangle (Gouraud, as D3D)
layout(location = 9) out vec2 v_uv;

void main() {
  precise vec4 world = u_model * vec4(a_position, 1.0);
  precise vec3 n = u_transform_normals ? u_normal_matrix * a_normal : a_normal;
  AclD3DMaterial m;
  m.diffuse = u_material_diffuse;
  m.ambient = u_material_ambient;
  m.emissive = u_baked ? acl_baked_emissive(a_baked) : u_material_emissive;
  v_d3d = acl_d3d_lighting(m, world.xyz, n);
  v_color = v_d3d;
  v_uv = a_uv;
  gl_Position = u_proj * (u_view * world);
}
