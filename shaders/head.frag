#version 460
#extension GL_GOOGLE_include_directive : require
// Skin: wrapped diffuse key light, a cool fill from the other side, a soft rim.
#include "render_bindings.glsl"

layout(location = 0) in vec3 vNormal;
layout(location = 1) in vec3 vWorld;
layout(location = 0) out vec4 outColor;

void main() {
  vec3 n = normalize(vNormal);
  vec3 light = normalize(camera.lightDir.xyz);
  vec3 view = normalize(camera.eye.xyz - vWorld);
  vec3 fill = normalize(vec3(-light.x, 0.3, -light.z));
  float key = max(0.0, (dot(n, light) + 0.3) / 1.3);
  float fillTerm = 0.25 * max(0.0, dot(n, fill));
  float rim = 0.15 * pow(1.0 - max(0.0, dot(n, view)), 3.0);
  vec3 skin = shading.skinColor.rgb;
  vec3 color = skin * (0.22 + 0.8 * key + fillTerm) + vec3(rim);
  outColor = vec4(color, 1.0);
}
