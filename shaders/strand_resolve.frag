#version 460
#extension GL_GOOGLE_include_directive : require
// The compute strand rasterizer's sums (strand_raster.comp) as a colour over the head: the
// weighted mean colour of the hair in the pixel, with alpha 1 - transmittance.
#include "render_bindings.glsl"

layout(std430, set = 0, binding = kBindingRasterPixels) readonly buffer Pixels { uint pixels[]; };
layout(location = 0) out vec4 outColor;

void main() {
  uint index = uint(gl_FragCoord.y) * uint(camera.viewport.x) + uint(gl_FragCoord.x);
  uint base = index * kRasterPixelWords;
  uint weight = pixels[base + 4u];
  if (weight == 0u) discard;
  vec3 color = vec3(pixels[base + 1u], pixels[base + 2u], pixels[base + 3u]) / float(weight);
  float alpha = 1.0 - exp(-float(pixels[base + 5u]) / kRasterFixedPoint);
  outColor = vec4(color, alpha);
}
