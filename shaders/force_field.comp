#version 460
#extension GL_GOOGLE_include_directive : require
// The GSFS force field at the frame's time (§4.1.2): one invocation per cell sums the cell's
// entries (each stroke group's field at full strength where it reaches, splatted once on the host:
// sparseForceField, ForceFieldBuffers.h) times their groups' time factors: 0 before the group's
// startTime; then a gust (duration > 0) fades linearly to 0 over its duration, a steady wind
// (duration <= 0) stays at 1. A frame costs the cells and their entries: not the strokes' lengths,
// and not the strokes times the cells.
//
// CPU twin: reference/ForceFieldReference.cpp, forceField().
#include "hair_shared.h"

layout(local_size_x = kWorkgroupSize, local_size_x_id = 0) in; // size: ComputePass::setWorkgroupSize
layout(push_constant) uniform Push { ForceFieldPush push; };

#define HS_KERNEL_BUFFERS HS_FORCE_FIELD_BUFFERS
#include "kernel_buffers.glsl"

float timeFactor(ForceGroupGpu g, float time) {
  if (time < g.startTime) return 0.0;
  if (g.duration > 0.0) return max(0.0, 1.0 - (time - g.startTime) / g.duration);
  return 1.0;
}

void main() {
  uint cell = gl_GlobalInvocationID.x;
  if (cell >= push.cellCount) return;
  vec3 force = vec3(0.0);
  uint end = cellStarts[cell + 1u];
  for (uint e = cellStarts[cell]; e < end; ++e) {
    ForceEntryGpu entry = entries[e];
    force += timeFactor(groups[entry.group], push.time) * vec3(entry.forceX, entry.forceY, entry.forceZ);
  }
  fieldForces[cell] = vec4(force, 0.0);
}
