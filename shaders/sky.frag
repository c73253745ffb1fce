#version 410 core
// NON-RETAIL sky background (`render --sky gradient`; retail clears to black and draws sky
// objects, docs/gpu.md "Sky"): exactly the fog colour at and below the horizon, a little deeper
// towards the zenith, and a sun glow in the direction u_sun_dir (toward the sun) when it is above
// the horizon.
#include "lighting.glsl"

layout(location = 10) in vec3 v_ray;
uniform vec3 u_sun_dir;
uniform vec3 u_sun_color;
layout(location = 0) out vec4 frag_color;

void main() {
  vec3 r = normalize(v_ray);
  float up = clamp(r.z, 0.0, 1.0);
  vec3 c = mix(fog_color.rgb, fog_color.rgb * vec3(0.55, 0.65, 0.85), smoothstep(0.0, 0.7, up));
  float sl = length(u_sun_dir);
  if (sl > 0.0) {
    vec3 s = u_sun_dir / sl;
    float a = max(dot(r, s), 0.0);
    c += u_sun_color * (pow(a, 600.0) * 1.5 + pow(a, 12.0) * 0.25) * step(-0.02, s.z);
  }
  frag_color = vec4(clamp(c, 0.0, 1.0), 1.0);
}
