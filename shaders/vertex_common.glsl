// The per-vertex part every lit surface shares: light the vertex (or hand the normal on for
// per-pixel models) and fill the varyings surface.glsl reads. v_lit and v_bytes are what the
// transform-feedback parity tests capture.
out vec3 v_color;   // the colour interpolated across the triangle
out vec3 v_lit;     // the float lit colour (light_vertex)
out vec3 v_bytes;   // to_rgba8 of it, as floats 0..255
out vec3 v_normal;  // for per-pixel models
out vec3 v_world;
out vec3 v_albedo;
out float v_depth;  // view depth, for fog

void acl_vertex(vec3 world, vec3 n, vec3 albedo, float depth) {
  v_lit = acl_light(n, world);
  v_bytes = acl_to_bytes(v_lit);
#ifdef ACLIGHT_TRUNCATE_BYTES
  // Retail's vertex diffuse is trunc(c·255) bytes, interpolated by the rasteriser (spec §4.10).
  v_color = v_bytes / 255.0;
#else
  v_color = v_lit;
#endif
  v_normal = n;
  v_world = world;
  v_albedo = albedo;
  v_depth = depth;
}
