#version 410 core
// Objects and sky objects outdoors (docs/gpu.md "Objects", "Sky pass"): Direct3D 9 fixed-function
// vertex lighting (d3d_lighting.glsl) with the sun in slot 0 and the quantised world ambient,
// the part material (diffuse, ambient, emissive = luminosity), NORMALIZENORMALS, and retail's
// radial vertex fog (lighting.glsl's fog on the SceneLighting block).
#include "lighting.glsl"
#include "d3d_lighting.glsl"

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;

uniform mat4 u_model;         // frame and mesh scale
uniform mat3 u_normal_matrix; // the frame's rotation (normals are renormalised after it)
uniform mat4 u_view;
uniform mat4 u_proj;
uniform vec3 u_material_diffuse;
uniform vec3 u_material_ambient;
uniform vec3 u_material_emissive;
uniform vec2 u_uv_offset;  // SetTextureVelocity's scroll
uniform vec3 u_eye;
uniform bool u_fog;

layout(location = 8) out vec3 v_d3d;  // the lit colour (what the parity tests capture)
layout(location = 9) out vec2 v_uv;
layout(location = 6) out float v_fog;

void main() {
  precise vec4 world = u_model * vec4(a_position, 1.0);
  AclD3DMaterial m;
  m.diffuse = u_material_diffuse;
  m.ambient = u_material_ambient;
  m.emissive = u_material_emissive;
  precise vec3 n = u_normal_matrix * a_normal;
  v_d3d = acl_d3d_lighting(m, world.xyz, n);
  v_uv = a_uv + u_uv_offset;
  v_fog = u_fog ? acl_fog_factor(world.xyz, u_eye) : 1.0;
  gl_Position = u_proj * (u_view * world);
}
