#version 410 core
// The NON-RETAIL gradient sky background: one full-screen triangle at the far plane; sky.frag
// colours each pixel by its view ray.
uniform mat4 u_inv_view_proj;
layout(location = 10) out vec3 v_ray;

void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)) * 2.0 - 1.0;
  gl_Position = vec4(p, 1.0, 1.0);
  vec4 far = u_inv_view_proj * vec4(p, 1.0, 1.0);
  vec4 near = u_inv_view_proj * vec4(p, -1.0, 1.0);
  v_ray = far.xyz / far.w - near.xyz / near.w;
}
