#version 460
// Line fragments: the segment's colour and coverage alpha, shaded once per segment (hair_line.vert).
layout(location = 0) flat in vec4 vColor;
layout(location = 0) out vec4 outColor;

void main() { outColor = vColor; }
