#version 460
#extension GL_GOOGLE_include_directive : require
// Rotation-minimising frames along each skeleton strand (skeleton_frames.glsl), starting from the
// scalp normal at the wisp's root (u,v). One wisp per invocation. In physics the dynamics kernel
// writes the frames itself, from the chain it holds (dynamics.comp); this pass serves the hairstyle
// at rest and key-frame playback.
#define HS_KERNEL_BUFFERS HS_SKELETON_FRAMES_BUFFERS
#include "formation_bindings.glsl"
#include "scalp_patch.glsl"
#include "skeleton_frames.glsl"

// Control points are read as vec4 texels (gathered for 8 invocations at once on lavapipe): a
// ControlPointGpu is 2, its position first.
vec3 pointAt(uint i) { return texelFetch(controlPoints, int(2u * i)).xyz; }

vec3 tangentAt(uint first, uint j, uint count) {
  return skeletonTangent(pointAt(first + (j == 0u ? 0u : j - 1u)), pointAt(first + min(j + 1u, count - 1u)));
}

void main() {
  uint index = gl_GlobalInvocationID.x;
  if (index >= push.count) return;
  WispGpu wisp = wisps[index];
  uint first = wisp.firstControlPoint;
  uint count = wisp.controlPointCount;

  vec3 tangent = tangentAt(first, 0u, count);
  vec3 normal = skeletonRootFrameNormal(tangent, skeletonRootNormal(wisp.rootUV));
  frames[first] = skeletonFrame(tangent, normal);
  for (uint j = 1u; j < count; ++j) {
    vec3 nextTangent = tangentAt(first, j, count);
    normal = skeletonCarriedNormal(tangent, normal, pointAt(first + j) - pointAt(first + j - 1u), nextTangent);
    tangent = nextTangent;
    frames[first + j] = skeletonFrame(tangent, normal);
  }
}
