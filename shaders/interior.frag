#version 410 core
// Interiors: texture stage 0 MODULATE(texture, lit colour) for colour and alpha (u_albedo
// multiplies the lit colour; without a texture the stage passes the lit colour through), alpha
// the material's diffuse alpha; the alpha test D3DCMP_GREATEREQUAL against u_alpha_ref
// (D3DPolyRender::SetSurface, docs/interior.md "Drawing cells").
layout(location = 8) in vec3 v_d3d;
layout(location = 0) in vec3 v_color;
layout(location = 9) in vec2 v_uv;
uniform vec3 u_albedo;
uniform float u_alpha;
uniform bool u_textured;
uniform sampler2D u_texture;
uniform bool u_alpha_test;
uniform float u_alpha_ref;
layout(location = 0) out vec4 frag_color;

void main() {
  precise vec4 c = vec4(clamp(v_color * u_albedo, 0.0, 1.0), u_alpha);
  if (u_textured) c *= texture(u_texture, v_uv);
  if (u_alpha_test && !(c.a >= u_alpha_ref)) discard;
  frag_color = c;
}
