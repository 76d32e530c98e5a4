#version 460
#extension GL_GOOGLE_include_directive : require
// Strands as camera-facing ribbons pulled from the render points: one instanced draw per wisp,
// instance = strand (below full density a strand of the wisp in level-of-detail order, so a draw
// of fewer instances draws a prefix of that order), two vertices per render point in a triangle
// strip. Ribbons narrower than push.minPixels (a pixel at full density) are drawn that wide with
// alpha scaled by their true coverage, so thousands of thin strands blend into hair, not noise.
#include "render_bindings.glsl"

layout(std430, set = 0, binding = kBindingRenderPointsIn) readonly buffer RenderPoints { vec4 renderPoints[]; };
layout(std430, set = 0, binding = kBindingRenderStrands) readonly buffer Strands { StrandGpu strands[]; };
layout(std430, set = 0, binding = kBindingRenderStrandOrder) readonly buffer StrandOrder { uint strandOrder[]; };

layout(location = 0) out vec3 vTangent;
layout(location = 1) out vec3 vWorld;
layout(location = 2) out float vAlong;
layout(location = 3) out float vCoverage;
layout(location = 4) out float vSide;
layout(location = 5) flat out uint vStrand;
layout(push_constant) uniform Push { HairDrawPush push; };

void main() {
  uint strandIndex = push.levelOrder != 0u ? strandOrder[gl_InstanceIndex] : uint(gl_InstanceIndex);
  StrandGpu strand = strands[strandIndex];
  uint count = strand.renderPointCount;
  uint i = min(uint(gl_VertexIndex) >> 1u, count - 1u);
  float side = (gl_VertexIndex & 1) == 0 ? -1.0 : 1.0;
  uint base = strand.firstRenderPoint;
  vec4 point = renderPoints[base + i];
  vec3 prev = renderPoints[base + (i > 0u ? i - 1u : 0u)].xyz;
  vec3 next = renderPoints[base + min(i + 1u, count - 1u)].xyz;
  vec3 tangent = normalize(next - prev + vec3(1e-9, 0.0, 0.0));

  vec4 clip = camera.viewProjection * vec4(point.xyz, 1.0);
  vec4 clipAhead = camera.viewProjection * vec4(point.xyz + tangent * 0.001, 1.0);
  vec2 screen = clip.xy / clip.w * camera.viewport;
  vec2 screenAhead = clipAhead.xy / clipAhead.w * camera.viewport;
  vec2 direction = screenAhead - screen;
  direction = dot(direction, direction) > 1e-12 ? normalize(direction) : vec2(1.0, 0.0);
  vec2 across = vec2(-direction.y, direction.x);

  float widthPixels = point.w * push.widthScale * camera.focalPixels / max(clip.w, 1e-6);
  float drawnPixels = max(widthPixels, push.minPixels);
  clip.xy += across * (side * 0.5 * drawnPixels) * (2.0 / camera.viewport) * clip.w;

  gl_Position = clip;
  vTangent = tangent;
  vWorld = point.xyz;
  vAlong = count > 1u ? float(i) / float(count - 1u) : 0.0;
  vCoverage = widthPixels / drawnPixels;
  vSide = side;
  vStrand = push.firstStrand + strandIndex;
}
