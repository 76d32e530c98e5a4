#version 460
#extension GL_GOOGLE_include_directive : require
// Head collision of the render points (§4.1): every point of a strand but its root, which sits on
// the scalp by construction, is pushed out of the head's signed distance field to at least `margin`
// outside. One strand per invocation; points are read and written straight in the buffer.
#include "hair_shared.h"

layout(local_size_x = kWorkgroupSize, local_size_x_id = 0) in; // size: ComputePass::setWorkgroupSize
layout(push_constant) uniform Push { CollisionPush push; };

#define HS_KERNEL_BUFFERS HS_HEAD_COLLISION_BUFFERS
#include "kernel_buffers.glsl"

#include "head_sdf.glsl"

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= push.count) return;
  StrandGpu strand = strands[i];
  for (uint k = 1u; k < strand.renderPointCount; ++k) {
    uint index = strand.firstRenderPoint + k;
    vec4 p = points[index];
    vec3 moved = pushOutOfHead(p.xyz, push.margin);
    // Points already outside are left untouched (not even rewritten).
    if (any(notEqual(moved, p.xyz))) points[index] = vec4(moved, p.w);
  }
}
