#version 460
#extension GL_GOOGLE_include_directive : require
// Ribbon fragments: the strand's shading (hair_shading.glsl), alpha from the ribbon's pixel
// coverage, softened toward its edges.
#include "render_bindings.glsl"
#include "hash.glsl"
#include "hair_shading.glsl"

layout(location = 0) in vec3 vTangent;
layout(location = 1) in vec3 vWorld;
layout(location = 2) in float vAlong;
layout(location = 3) in float vCoverage;
layout(location = 4) in float vSide;
layout(location = 5) flat in uint vStrand;
layout(location = 0) out vec4 outColor;

void main() {
  vec3 color = hairColor(normalize(vTangent), vWorld, vAlong, vStrand);
  float edge = 1.0 - 0.6 * smoothstep(0.5, 1.0, abs(vSide));
  outColor = vec4(color, shading.opacity * vCoverage * edge);
}
