// The scene lighting block and the one lighting formula every shader uses (issue 5). The block
// is SceneLightingUbo (include/aclight/ubo.hpp), std140. The formula is light_vertex
// (include/aclight/lighting.hpp, docs/lighting.md "Operation order") in the same float
// operation order, written out instead of dot()/max()/min() so no driver can reassociate it:
//   dot = n.x*s.x + (n.y*s.y + n.z*s.z);  d = dot > floor ? dot : floor;
//   c = sun_rgb*d + ambient;               c = c < ceiling ? c : ceiling   (per channel)
// llvmpipe neither fuses multiply-add nor reassociates, so the result is bit-identical to the
// CPU reference (tests/gpu/gl_parity_test.cpp). Every variable of the lighting, byte and fog
// arithmetic is `precise` (GLSL 4.00; the stages are #version 410 core), so a driver that would
// fuse a*b + c into one fma or reorder a sum must keep the written order and roundings too
// (docs/gpu.md "What precise guarantees"). The varyings have fixed locations (docs/gpu.md
// "Exporting the shaders") so stages cross-compiled to HLSL or MSL still match up. Every LightingModel preset reduces to these
// constants (make_frame_lighting); the per-model differences are the stage defines:
//   ACLIGHT_TRUNCATE_BYTES  retail terrain: truncate to bytes before interpolation
//                           (ACRender::landPolyDraw, docs/lighting.md "retail-terrain")
//   ACLIGHT_PER_PIXEL       legacy-mesh: the formula runs in the fragment shader
//   ACLIGHT_UBO_LAYOUT_A    the block is Layout A (ambient × cell_ambient.w in the shader)
// lights[0] is the sun; lights[1..7] are reserved and not read. Indoors retail lights objects
// and cells with D3D hardware lights instead: d3d_lighting.glsl and interior.vert (issue 12).

struct AclLight {
  vec4 dir_and_range;        // directional: toward the light, range 0; point: position, range
  vec4 color_and_intensity;  // rgb per unit N·L; w multiplies rgb for lights[1..]
};

layout(std140) uniform SceneLighting {
  vec4 cell_ambient;
  AclLight lights[8];
  float ndotl_floor;
  float ceiling;
  int light_count;
  int ubo_layout;
  vec4 fog_color;
  vec4 fog_params;  // min, max, enabled, 0
};

vec3 acl_ambient() {
#ifdef ACLIGHT_UBO_LAYOUT_A
  precise vec3 a = cell_ambient.xyz * cell_ambient.w;
  return a;
#else
  return cell_ambient.xyz;
#endif
}

// The lit colour of a surface with normal n (float, before bytes). p, the world position, is
// not used by the sun-and-ambient formula.
vec3 acl_light(vec3 n, vec3 p) {
  vec3 s = lights[0].dir_and_range.xyz;
  precise float yz = n.y * s.y + n.z * s.z;
  precise float dt = n.x * s.x + yz;
  float d = dt > ndotl_floor ? dt : ndotl_floor;
  precise vec3 c = lights[0].color_and_intensity.rgb * d + acl_ambient();
  c.r = c.r < ceiling ? c.r : ceiling;
  c.g = c.g < ceiling ? c.g : ceiling;
  c.b = c.b < ceiling ? c.b : ceiling;
  return c;
}

// to_byte (include/aclight/lighting.hpp): clamp to [0, 1], then trunc(c·255) computed exactly in
// float: k = floor(c·255); byte = (c·256 − k >= c) ? k : k − 1. c·256 is exact.
float acl_to_byte(float c) {
  c = c < 1.0 ? c : 1.0;
  c = c > 0.0 ? c : 0.0;
  precise float k = floor(c * 255.0);
  precise float rem = c * 256.0 - k;
  return rem >= c ? k : k - 1.0;
}

vec3 acl_to_bytes(vec3 c) { return vec3(acl_to_byte(c.r), acl_to_byte(c.g), acl_to_byte(c.b)); }

// Retail fog (include/aclight/fog.hpp, docs/gpu.md "Fog"): D3D linear vertex fog with
// RANGEFOGENABLE, so per vertex on the radial eye-to-vertex distance d,
// f = clamp01((end − d)/(end − start)), in the float order of fog_distance and fog_factor.
float acl_fog_factor(vec3 p, vec3 eye) {
  precise vec3 e = p - eye;
  precise float yz = e.y * e.y + e.z * e.z;
  precise float d = sqrt(e.x * e.x + yz);
  precise float span = fog_params.y - fog_params.x;
  if (span == 0.0) return d < fog_params.y ? 1.0 : 0.0;
  precise float f = (fog_params.y - d) / span;
  f = f > 0.0 ? f : 0.0;
  return f < 1.0 ? f : 1.0;
}

// The device's blend of the final colour: f·c + (1 − f)·fog colour (apply_fog).
vec3 acl_fog_blend(vec3 c, float f) {
  precise float g = 1.0 - f;
  precise vec3 blended = fog_color.rgb * g + c * f;
  return blended;
}
