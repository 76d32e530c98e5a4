#version 460
#extension GL_GOOGLE_include_directive : require
// Line fragments: the strand's shading (hair_shading.glsl) with the line's coverage as alpha.
#include "render_bindings.glsl"
#include "hash.glsl"
#include "hair_shading.glsl"

layout(location = 0) flat in vec3 vTangent;
layout(location = 1) in vec3 vWorld;
layout(location = 2) in float vAlong;
layout(location = 3) in float vCoverage;
layout(location = 4) flat in uint vStrand;
layout(location = 0) out vec4 outColor;

void main() {
  outColor = vec4(hairColor(vTangent, vWorld, vAlong, vStrand), shading.opacity * vCoverage);
}
