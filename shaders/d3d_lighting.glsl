// Direct3D 9 fixed-function vertex lighting as retail configures it indoors (issue 12): the
// block is HardwareLightingUbo (include/aclight/d3d_lighting.hpp), std140, binding point 1: the
// device's D3DRS_AMBIENT and its eight light slots, with the per-light constants (unit
// direction, spot cosines) prepared on the CPU. The formula is d3d_light_vertex
// (src/interior/d3d_vertex_lighting.cpp) in the same float operation order, with the dot
// products written out as x*x + (y*y + z*z), every intermediate `precise` (lighting.glsl);
// docs/interior.md "Hardware lights" gives the tolerance measured against the CPU on llvmpipe.

struct AclD3DLight {
  vec4 position_range;  // xyz position (point, spot), w range
  vec4 direction_type;  // xyz unit Direction (the way the light travels), w: 0 off, 1 point,
                        // 2 spot, 3 directional (D3DLIGHTTYPE)
  vec4 diffuse;         // rgb Ld
  vec4 attenuation;     // attenuation0, 1, 2, spot falloff
  vec4 spot;            // cos(theta/2), cos(phi/2)
};

layout(std140) uniform HardwareLighting {
  vec4 d3d_ambient;  // D3DRS_AMBIENT as float(byte·f255)
  AclD3DLight d3d_lights[8];
};

// The material after the colour sources are resolved (D3DMaterial).
struct AclD3DMaterial {
  vec3 diffuse;   // Md
  vec3 ambient;   // Ma
  vec3 emissive;  // Me
};

float acl_dot3(vec3 a, vec3 b) {
  precise float d = a.x * b.x + (a.y * b.y + a.z * b.z);
  return d;
}

// float(byte·f255), the client's byte → float, exactly: a normalised unsigned-byte attribute is
// turned back into its byte (c·255 is within far less than 0.5 of it) and multiplied by
// f255 = 0x3B808081 (one rounding of an exact product, as on the CPU).
vec3 acl_bytes_to_float(vec3 normalised) {
  precise vec3 f = floor(normalised * 255.0 + 0.5) * uintBitsToFloat(0x3B808081u);
  return f;
}

// The emissive of a static-baked env-cell vertex (the emissive source is the vertex colour:
// D3DPolyRender::RenderMeshSubset), the baked RGBA8 read as a normalised attribute.
vec3 acl_baked_emissive(vec4 baked_color) { return acl_bytes_to_float(baked_color.rgb); }

float acl_clamp01(float c) {
  c = c > 0.0 ? c : 0.0;
  return c < 1.0 ? c : 1.0;
}

// clamp01(Me + Ma·Amb + Σ Md·Ld·max(0, N̂·L̂)·atten·spot) for a vertex at p with normal n (the
// frame the lights are in); NORMALIZENORMALS = 1.
vec3 acl_d3d_lighting(AclD3DMaterial m, vec3 p, vec3 n) {
  precise float len = sqrt(acl_dot3(n, n));
  precise vec3 nn = len > 0.0 ? n / len : vec3(0.0);
  precise vec3 c = m.emissive + m.ambient * d3d_ambient.rgb;
  for (int i = 0; i < 8; ++i) {
    int type = int(d3d_lights[i].direction_type.w);
    if (type == 0) continue;
    precise vec3 l;
    precise float att;
    if (type == 3) {
      l = -d3d_lights[i].direction_type.xyz;
      att = 1.0;
    } else {
      precise vec3 v = d3d_lights[i].position_range.xyz - p;
      float d2 = acl_dot3(v, v);
      precise float d = sqrt(d2);
      if (!(d <= d3d_lights[i].position_range.w) || !(d > 0.0)) continue;
      l = v / d;
      vec4 a = d3d_lights[i].attenuation;
      att = 1.0 / ((a.x + a.y * d) + a.z * d2);
    }
    float ndl = acl_dot3(nn, l);
    if (!(ndl > 0.0)) continue;
    precise float spot = 1.0;
    if (type == 2) {
      float rho = -acl_dot3(d3d_lights[i].direction_type.xyz, l);
      vec4 s = d3d_lights[i].spot;
      if (rho > s.x) {
        spot = 1.0;
      } else if (rho <= s.y) {
        spot = 0.0;
      } else {
        spot = pow((rho - s.y) / (s.x - s.y), d3d_lights[i].attenuation.w);
      }
      if (!(spot > 0.0)) continue;
    }
    precise float f = (ndl * att) * spot;
    c += (m.diffuse * d3d_lights[i].diffuse.rgb) * f;
  }
  return vec3(acl_clamp01(c.r), acl_clamp01(c.g), acl_clamp01(c.b));
}
