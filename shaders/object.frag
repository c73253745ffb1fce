#version 410 core
// Texture stage 0 MODULATE(texture, lit colour) for colour and alpha, the alpha test
// (D3DCMP_GREATEREQUAL against the byte reference) and the fog blend of D3D vertex fog.
#include "lighting.glsl"

layout(location = 8) in vec3 v_d3d;
layout(location = 9) in vec2 v_uv;
layout(location = 6) in float v_fog;
uniform sampler2D u_texture;
uniform float u_alpha;      // the diffuse alpha (material or vertex colour)
uniform bool u_alpha_test;
uniform float u_alpha_ref;  // 0..255
layout(location = 0) out vec4 frag_color;

void main() {
  vec4 t = texture(u_texture, v_uv);
  precise vec3 c = clamp(v_d3d * t.rgb, 0.0, 1.0);
  precise float a = t.a * u_alpha;
  precise float a_byte = floor(a * 255.0 + 0.5);
  if (u_alpha_test && a_byte < u_alpha_ref) discard;
  frag_color = vec4(v_fog < 1.0 ? acl_fog_blend(c, v_fog) : c, a);
}
