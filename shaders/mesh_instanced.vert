#version 410 core
// Instanced objects: as mesh.vert, the model matrix per instance (locations 3–6). Normals are
// transformed by the instance's rotation and renormalised (NORMALIZENORMALS = 1) unless
// u_transform_normals is false.
#include "lighting.glsl"
#include "vertex_common.glsl"

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_albedo;
layout(location = 3) in mat4 a_model;

uniform bool u_transform_normals;
uniform mat4 u_view;
uniform mat4 u_proj;

void main() {
  precise vec4 world = a_model * vec4(a_position, 1.0);
  precise vec3 n = u_transform_normals ? normalize(mat3(a_model) * a_normal) : a_normal;
  vec4 view = u_view * world;
  acl_vertex(world.xyz, n, a_albedo.rgb);
  gl_Position = u_proj * view;
}
