#version 460
#extension GL_GOOGLE_include_directive : require
// GSFS force field splat (§4.1.2, Fig. 7), once per set of strokes: one invocation per (group,
// cell) gathers every segment of the group whose midpoint lies in this cell, or within
// `falloffCells` cells of it (Chebyshev distance d, weight 1 - d / (falloffCells + 1)), and sums
// weight * strength * direction: the group's field at full strength. A gather, not a scatter: no
// atomics, and the sum runs in segment order, so the result is deterministic. force_field.comp
// weighs these fields by their groups' time factors every frame.
//
// CPU twin: reference/ForceFieldReference.cpp, forceField() (which applies each segment's time
// factor inside the sum).
#include "hair_shared.h"

layout(local_size_x = kWorkgroupSize, local_size_x_id = 0) in; // size: ComputePass::setWorkgroupSize
layout(push_constant) uniform Push { ForceFieldPush push; };

#define HS_KERNEL_BUFFERS HS_FORCE_SPLAT_BUFFERS
#include "kernel_buffers.glsl"

void main() {
  uint index = gl_GlobalInvocationID.x;
  if (index >= push.cellCount * push.groupCount) return;
  uint group = index / push.cellCount;
  uint cellIndex = index % push.cellCount;
  ivec3 cell = ivec3(int(cellIndex % fieldGrid.cellsX), int((cellIndex / fieldGrid.cellsX) % fieldGrid.cellsY),
                     int(cellIndex / (fieldGrid.cellsX * fieldGrid.cellsY)));
  ivec3 cells = ivec3(int(fieldGrid.cellsX), int(fieldGrid.cellsY), int(fieldGrid.cellsZ));
  int falloffCells = int(push.falloffCells);

  vec3 force = vec3(0.0);
  uint first = groups[group].firstSegment;
  uint end = first + groups[group].segmentCount;
  for (uint i = first; i < end; ++i) {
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
    float weight = 1.0 - float(d) / float(falloffCells + 1);
    force += (weight * s.strength) * normalize(direction);
  }
  groupForces[index] = vec4(force, 0.0);
}
