#version 330 core
// Interiors: the lit colour times the surface colour (texture stage MODULATE; a flat albedo
// stands in for the texture here), alpha the material's diffuse alpha.
in vec3 v_d3d;
in vec3 v_color;
uniform vec3 u_albedo;
uniform float u_alpha;
out vec4 frag_color;

void main() { frag_color = vec4(clamp(v_color * u_albedo, 0.0, 1.0), u_alpha); }
