#version 460
#extension GL_GOOGLE_include_directive : require
// Kajiya-Kay hair shading: diffuse from the sine of the tangent-light angle, a white primary
// highlight and a coloured secondary one shifted along the strand, darker toward the root where
// the hair is dense, and a small per-strand brightness variation.
#include "render_bindings.glsl"
#include "hash.glsl"

layout(location = 0) in vec3 vTangent;
layout(location = 1) in vec3 vWorld;
layout(location = 2) in float vAlong;
layout(location = 3) in float vCoverage;
layout(location = 4) in float vSide;
layout(location = 5) flat in uint vStrand;
layout(location = 0) out vec4 outColor;

float kajiyaKaySpecular(vec3 tangent, vec3 halfway, float shift, float power) {
  float th = dot(tangent, halfway) + shift;
  return pow(max(sqrt(max(0.0, 1.0 - th * th)), 0.0), power);
}

void main() {
  vec3 tangent = normalize(vTangent);
  vec3 light = normalize(camera.lightDir.xyz);
  vec3 view = normalize(camera.eye.xyz - vWorld);
  vec3 halfway = normalize(light + view);

  float tl = dot(tangent, light);
  float diffuse = sqrt(max(0.0, 1.0 - tl * tl));
  float variation = 0.85 + 0.3 * unitFloat(pcgHash(vStrand));
  vec3 base = mix(shading.rootColor.rgb, shading.tipColor.rgb, vAlong) * variation;
  float depthShade = mix(0.7, 1.0, smoothstep(0.0, 0.25, vAlong));

  float primary = kajiyaKaySpecular(tangent, halfway, 0.0, shading.specularPower);
  float secondary = kajiyaKaySpecular(tangent, halfway, shading.secondaryShift, shading.specularPower * 0.5);
  vec3 color = base * depthShade * (0.35 + 0.75 * diffuse) +
               shading.specularStrength * (0.5 * primary * vec3(1.0) + 0.6 * secondary * base) * depthShade;

  float edge = 1.0 - 0.6 * smoothstep(0.5, 1.0, abs(vSide));
  outColor = vec4(color, shading.opacity * vCoverage * edge);
}
