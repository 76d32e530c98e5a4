#version 460
#extension GL_GOOGLE_include_directive : require
// Head collision of the render points (§4.1): every point of a strand but its root, which sits on
// the scalp by construction, is pushed out of the head's signed distance field to at least `margin`
// outside. One strand per invocation; points are read and written straight in the buffer.
//
// The strand is walked in spans of one control-point segment (its render points per segment). The
// points at the ends of a span are sampled; a point inside the span is outside the margin, with no
// Newton steps of its own, when the slope bound (GridGpu.cellSize.w) says so from either end:
//   d(p) >= d(end) - slopeBound * |p - end| >= margin.
// So the result is the same as pushing every point (reference/CollisionReference.cpp does). This
// is the `bound` method (push.spanBound); the default samples every point: on lavapipe 22.3 a
// branch's body runs masked for the whole SIMD group of 8 strands, and with the grid fetched as
// texels the bound saves nothing measurable (docs/performance.md).
#include "hair_shared.h"

layout(local_size_x = kWorkgroupSize, local_size_x_id = 0) in; // size: ComputePass::setWorkgroupSize
layout(push_constant) uniform Push { CollisionPush push; };

#define HS_KERNEL_BUFFERS HS_HEAD_COLLISION_BUFFERS
#include "kernel_buffers.glsl"

#include "head_sdf.glsl"

// Pushes points[index] out when `mayBeInside`; a point already outside is not rewritten.
void collide(uint index, vec4 p, bool mayBeInside) {
  if (!mayBeInside) return;
  vec3 moved = pushOutOfHead(p.xyz, push.margin);
  if (any(notEqual(moved, p.xyz))) points[index] = vec4(moved, p.w);
}

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= push.count) return;
  StrandGpu strand = strands[i];
  uint first = strand.firstRenderPoint;
  uint last = strand.renderPointCount - 1u;
  if (strand.renderPointCount < 2u) return;
  uint span = max(1u, last / max(1u, strand.pointCount - 1u));
  float slope = sdfGrid.cellSize.w;

  vec4 a = points[first];
  float da = headDistance(a.xyz);
  for (uint start = 0u; start < last; start += span) {
    uint end = min(start + span, last);
    vec4 b = points[first + end];
    float db = headDistance(b.xyz);
    for (uint k = start + 1u; k < end; ++k) {
      vec4 p = points[first + k];
      float bound = max(da - slope * distance(p.xyz, a.xyz), db - slope * distance(p.xyz, b.xyz));
      collide(first + k, p, push.spanBound == 0u || bound < push.margin);
    }
    collide(first + end, b, db < push.margin);
    a = b;
    da = db;
  }
}
