// The fragment part every lit surface shares: the interpolated colour (or the per-pixel
// formula), times the albedo (texture stage MODULATE, spec §4.10 item 4), then fog.
in vec3 v_color;
in vec3 v_normal;
in vec3 v_world;
in vec3 v_albedo;
in float v_depth;
uniform bool u_fog;
out vec4 frag_color;

void acl_surface() {
#ifdef ACLIGHT_PER_PIXEL
  vec3 c = acl_light(normalize(v_normal), v_world);
#else
  vec3 c = v_color;
#endif
  c = clamp(c * v_albedo, 0.0, 1.0);
  frag_color = vec4(acl_apply_fog(c, v_depth, u_fog), 1.0);
}
