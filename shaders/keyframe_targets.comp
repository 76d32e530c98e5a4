#version 460
#extension GL_GOOGLE_include_directive : require
// The physics–key-frame hybrid: this frame's key-frame path (the skeleton control points written by
// keyframe_interpolate.comp) becomes the rest state the dynamics pull toward. The root mass is put
// on the path's root and held there; every later mass gets the path's node as its shape target and
// the path's segment as its rest length and rest direction (in the wisp's root frame), so growing
// hair lengthens and a key's new shape is what bending returns to. Detail vectors are zero: the
// masses are the path's nodes. One track per invocation.
//
// CPU twin: reference/KeyFrameReference.cpp, keyFrameTargets().
#include "keyframe_shared.h"

layout(local_size_x = kWorkgroupSize, local_size_x_id = 0) in; // size: ComputePass (per-wisp: kWispWorkgroupSize)
layout(push_constant) uniform Push { KeyTargetsPush push; };

#define HS_KERNEL_BUFFERS HS_KEYFRAME_TARGETS_BUFFERS
#include "kernel_buffers.glsl"

void main() {
  uint wisp = gl_GlobalInvocationID.x;
  if (wisp >= push.trackCount) return;
  uint first = wisps[wisp].firstControlPoint;
  uint count = wisps[wisp].controlPointCount;
  vec3 tangent = rootFrames[wisp].tangent.xyz;
  vec3 normal = rootFrames[wisp].normal.xyz;
  vec3 binormal = rootFrames[wisp].binormal.xyz;
  // The path's nodes are read as vec4 texels (a ControlPointGpu is 2, its position first), gathered
  // for 8 invocations at once on lavapipe; each node's parent is carried from the step before.
  vec3 root = texelFetch(controlPoints, int(2u * first)).xyz;
  masses[first].position = vec4(root, 0.0);
  masses[first].previous = vec4(root, 0.0);
  rest[first] = MassRestGpu(vec4(root, 0.0), vec4(0.0), vec4(0.0));
  vec3 parent = root;
  for (uint j = 1u; j < count; ++j) {
    vec3 p = texelFetch(controlPoints, int(2u * (first + j))).xyz;
    vec3 d = p - parent;
    parent = p;
    float len = length(d);
    vec3 u = len > 1e-12 ? d / len : vec3(0.0);
    rest[first + j] = MassRestGpu(vec4(p, len), vec4(dot(u, tangent), dot(u, normal), dot(u, binormal), 0.0), vec4(0.0));
  }
}
