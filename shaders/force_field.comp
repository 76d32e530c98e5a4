#version 460
#extension GL_GOOGLE_include_directive : require
// GSFS force field splat (§4.1.2, Fig. 7): one invocation per grid cell gathers every lifted stroke
// segment whose midpoint lies in this cell, or within `falloffCells` cells of it (Chebyshev
// distance d, weight 1 - d / (falloffCells + 1)), and sums weight * timeFactor * strength *
// direction. A gather, not a scatter: no atomics, and the sum runs in segment order, so the result
// is deterministic. timeFactor: 0 before the stroke's startTime; then a gust (duration > 0) fades
// linearly to 0 over its duration, a steady wind (duration <= 0) stays at 1.
//
// CPU twin: reference/ForceFieldReference.cpp, forceField().
#include "hair_shared.h"

layout(local_size_x = kWorkgroupSize, local_size_x_id = 0) in; // size: ComputePass::setWorkgroupSize
layout(push_constant) uniform Push { ForceFieldPush push; };

#define HS_KERNEL_BUFFERS HS_FORCE_FIELD_BUFFERS
#include "kernel_buffers.glsl"

// fieldForces is not writeonly: force_field.glsl below reads it, and is included so the compiler
// checks fieldForce() against the same declarations the dynamics kernel uses.

#include "force_field.glsl"

float timeFactor(ForceSegmentGpu s, float time) {
  if (time < s.startTime) return 0.0;
  if (s.duration > 0.0) return max(0.0, 1.0 - (time - s.startTime) / s.duration);
  return 1.0;
}

void main() {
  uint index = gl_GlobalInvocationID.x;
  uint cellCount = fieldGrid.cellsX * fieldGrid.cellsY * fieldGrid.cellsZ;
  if (index >= cellCount) return;
  ivec3 cell = ivec3(int(index % fieldGrid.cellsX), int((index / fieldGrid.cellsX) % fieldGrid.cellsY),
                     int(index / (fieldGrid.cellsX * fieldGrid.cellsY)));
  ivec3 cells = ivec3(int(fieldGrid.cellsX), int(fieldGrid.cellsY), int(fieldGrid.cellsZ));
  int falloffCells = int(push.falloffCells);

  vec3 force = vec3(0.0);
  for (uint i = 0u; i < push.segmentCount; ++i) {
    ForceSegmentGpu s = segments[i];
    vec3 direction = s.end.xyz - s.start.xyz;
    if (dot(direction, direction) == 0.0) continue;
    vec3 mid = 0.5 * (s.start.xyz + s.end.xyz);
    vec3 rel = (mid - fieldGrid.origin.xyz) / fieldGrid.cellSize.xyz;
    // A midpoint outside the grid belongs to no cell (liftForceStroke never makes one).
    if (!(rel.x >= 0.0 && rel.y >= 0.0 && rel.z >= 0.0 && rel.x < float(cells.x) && rel.y < float(cells.y) &&
          rel.z < float(cells.z)))
      continue;
    ivec3 home = min(ivec3(rel), cells - ivec3(1));
    ivec3 offset = abs(cell - home);
    int d = max(offset.x, max(offset.y, offset.z));
    if (d > falloffCells) continue;
    float tf = timeFactor(s, push.time);
    if (tf == 0.0) continue;
    float weight = 1.0 - float(d) / float(falloffCells + 1);
    force += (weight * tf * s.strength) * normalize(direction);
  }
  fieldForces[index] = vec4(force, 0.0);
}
