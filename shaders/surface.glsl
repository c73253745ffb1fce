// The fragment part every lit surface shares: the interpolated colour (or the per-pixel formula),
// times the albedo, times the texel (texture stage MODULATE, ACRender::landPolyDraw (docs/
// lighting.md "retail-terrain")), then the fog blend with the interpolated vertex fog factor (1
// where fog is off: the blend then returns c exactly).
layout(location = 0) in vec3 v_color;
layout(location = 3) in vec3 v_normal;
layout(location = 4) in vec3 v_world;
layout(location = 5) in vec3 v_albedo;
layout(location = 6) in float v_fog;
layout(location = 0) out vec4 frag_color;

// `texel`: the stage-0 texture sample (vec3(1.0) for untextured draws: the product is then exact).
void acl_surface_modulated(vec3 texel) {
#ifdef ACLIGHT_PER_PIXEL
  precise vec3 c = acl_light(normalize(v_normal), v_world);
#else
  precise vec3 c = v_color;
#endif
  c = clamp(c * v_albedo * texel, 0.0, 1.0);
  frag_color = vec4(v_fog < 1.0 ? acl_fog_blend(c, v_fog) : c, 1.0);
}

void acl_surface() { acl_surface_modulated(vec3(1.0)); }
