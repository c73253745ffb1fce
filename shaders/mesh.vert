#version 410 core
// Objects: D3D fixed-function lighting per vertex (RenderDeviceD3D::SetCurrentMaterial,
// docs/interior.md "Hardware lights and materials") with the retail-object constants, or the legacy
// formulas. The normal is used as given when u_transform_normals is false (the parity tests);
// otherwise it is transformed and renormalised (NORMALIZENORMALS = 1).
#include "lighting.glsl"
#include "vertex_common.glsl"

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_albedo;

uniform mat4 u_model;
uniform mat3 u_normal_matrix;
uniform bool u_transform_normals;
uniform mat4 u_view;
uniform mat4 u_proj;

void main() {
  precise vec4 world = u_model * vec4(a_position, 1.0);
  precise vec3 n = u_transform_normals ? normalize(u_normal_matrix * a_normal) : a_normal;
  vec4 view = u_view * world;
  acl_vertex(world.xyz, n, a_albedo.rgb);
  gl_Position = u_proj * view;
}
