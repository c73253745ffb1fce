// The per-vertex part every lit surface shares: light the vertex (or hand the normal on for
// per-pixel models), the fog factor of the vertex, and the varyings surface.glsl reads. v_lit,
// v_bytes and v_fog are what the transform-feedback parity tests capture.
layout(location = 0) out vec3 v_color;   // the colour interpolated across the triangle
layout(location = 1) out vec3 v_lit;     // the float lit colour (light_vertex)
layout(location = 2) out vec3 v_bytes;   // to_rgba8 of it, as floats 0..255
layout(location = 3) out vec3 v_normal;  // for per-pixel models
layout(location = 4) out vec3 v_world;
layout(location = 5) out vec3 v_albedo;
// the fog factor (1: no fog), interpolated as D3D interpolates vertex fog
layout(location = 6) out float v_fog;

uniform vec3 u_eye;  // the eye, in the coordinates of `world`
uniform bool u_fog;  // FOGENABLE for this draw (fog_applies)

// `world` is the position the vertex is drawn at (terrain: with its −0.01 z offset).
void acl_vertex(vec3 world, vec3 n, vec3 albedo) {
  v_lit = acl_light(n, world);
  v_bytes = acl_to_bytes(v_lit);
#ifdef ACLIGHT_TRUNCATE_BYTES
  // Retail's vertex diffuse is trunc(c·255) bytes, interpolated by the rasteriser
  // (ACRender::landPolyDraw, docs/lighting.md "retail-terrain").
  v_color = v_bytes / 255.0;
#else
  v_color = v_lit;
#endif
  v_normal = n;
  v_world = world;
  v_albedo = albedo;
  v_fog = u_fog ? acl_fog_factor(world, u_eye) : 1.0;
}
