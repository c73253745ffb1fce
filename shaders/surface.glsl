// The fragment part every lit surface shares: the interpolated colour (or the per-pixel formula),
// times the albedo (texture stage MODULATE, ACRender::landPolyDraw (docs/lighting.md
// "retail-terrain")), then the fog blend with the interpolated vertex fog factor (1 where fog is
// off: the blend then returns c exactly).
in vec3 v_color;
in vec3 v_normal;
in vec3 v_world;
in vec3 v_albedo;
in float v_fog;
out vec4 frag_color;

void acl_surface() {
#ifdef ACLIGHT_PER_PIXEL
  vec3 c = acl_light(normalize(v_normal), v_world);
#else
  vec3 c = v_color;
#endif
  c = clamp(c * v_albedo, 0.0, 1.0);
  frag_color = vec4(v_fog < 1.0 ? acl_fog_blend(c, v_fog) : c, 1.0);
}
