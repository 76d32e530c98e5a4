#version 460
#extension GL_GOOGLE_include_directive : require
// Skeleton control points from the simulated masses (§4.1.1): mass + frame * detail vector, with
// the frames carried along the current mass chain, so waves and curls ride on the swinging chain.
// The formation passes then rebuild every imitator from these control points. One wisp per
// invocation.
#define HS_KERNEL_BUFFERS HS_RECONSTRUCT_BUFFERS
#include "dynamics_bindings.glsl"

void main() {
  uint wisp = gl_GlobalInvocationID.x;
  if (wisp >= params.wispCount) return;
  uint first = wisps[wisp].firstControlPoint;
  uint count = wisps[wisp].controlPointCount;
  ChainFrame frame = rootFrameOf(wisp);
  for (uint j = 0u; j < count; ++j) {
    vec3 p = masses[first + j].position.xyz;
    if (j > 0u) frame = advance(frame, masses[first + j - 1u].position.xyz, p);
    controlPoints[first + j].position = vec4(p + fromFrame(frame, rest[first + j].detail.xyz), 1.0);
  }
}
