#version 460
#extension GL_GOOGLE_include_directive : require
// The force-field arrows, flat coloured by their cell's force magnitude (field_arrows.vert).
layout(location = 0) flat in vec3 vColor;
layout(location = 0) out vec4 outColor;

void main() { outColor = vec4(vColor, 1.0); }
