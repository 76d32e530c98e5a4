// Rotation-minimising frames along a skeleton strand (double reflection), starting from the scalp
// normal at the root: the steps shared by the kernels that carry them (skeleton_frames.comp, which
// reads the skeleton as texels, and dynamics.comp, which has it in registers). Imitator offsets are
// carried along the strand in these frames, so a wisp keeps its cross-section where the skeleton
// bends. Requires hair_shared.h and scalp_patch.glsl.
//
// CPU twin: reference/FormationReference.cpp, skeletonFrames().
#ifndef HAIRSKETCH_SKELETON_FRAMES_GLSL
#define HAIRSKETCH_SKELETON_FRAMES_GLSL

// The scalp normal under a skeleton's root, at the wisp's root (u,v) (as spiral_roots.comp finds it
// for the skeleton strand, whose spiral radius is 0).
vec3 skeletonRootNormal(vec2 rootUV) {
  vec3 position, dPdu, dPdv;
  evaluatePatch(clamp(rootUV, vec2(0.0), vec2(1.0)), position, dPdu, dPdv);
  return normalize(cross(dPdu, dPdv));
}

// The unit tangent at a control point from its neighbours before and after (itself at an end).
vec3 skeletonTangent(vec3 before, vec3 after) {
  vec3 d = after - before;
  float len = length(d);
  return len > 1e-12 ? d / len : vec3(0.0, -1.0, 0.0);
}

// The root frame's normal: the scalp normal made perpendicular to the tangent.
vec3 skeletonRootFrameNormal(vec3 tangent, vec3 surfaceNormal) {
  vec3 normal = surfaceNormal - dot(surfaceNormal, tangent) * tangent;
  if (dot(normal, normal) < 1e-8) {
    // The strand leaves along the surface normal's line: any perpendicular will do.
    vec3 axis = abs(tangent.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0);
    normal = cross(tangent, axis);
  }
  return normalize(normal);
}

// The normal carried from the frame (tangent, normal) at control point j - 1 over the segment
// `segment` = P[j] - P[j-1] to the tangent `nextTangent` at j: reflected across the segment's
// bisector plane, then across the plane that takes the reflected tangent onto the next.
vec3 skeletonCarriedNormal(vec3 tangent, vec3 normal, vec3 segment, vec3 nextTangent) {
  float c1 = dot(segment, segment);
  vec3 reflectedNormal = normal;
  vec3 reflectedTangent = tangent;
  if (c1 > 1e-20) {
    reflectedNormal = normal - (2.0 / c1) * dot(segment, normal) * segment;
    reflectedTangent = tangent - (2.0 / c1) * dot(segment, tangent) * segment;
  }
  vec3 v2 = nextTangent - reflectedTangent;
  float c2 = dot(v2, v2);
  vec3 nextNormal = c2 > 1e-20 ? reflectedNormal - (2.0 / c2) * dot(v2, reflectedNormal) * v2 : reflectedNormal;
  // Re-orthonormalised against drift over long strands.
  return normalize(nextNormal - dot(nextNormal, nextTangent) * nextTangent);
}

FrameGpu skeletonFrame(vec3 tangent, vec3 normal) {
  return FrameGpu(vec4(tangent, 0.0), vec4(normal, 0.0), vec4(cross(tangent, normal), 0.0));
}

#endif
