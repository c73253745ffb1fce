#version 410 core
#include "lighting.glsl"
#include "surface.glsl"

void main() { acl_surface(); }
