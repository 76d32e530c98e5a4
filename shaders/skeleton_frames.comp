#version 460
#extension GL_GOOGLE_include_directive : require
// Rotation-minimising frames along each skeleton strand (double reflection), starting from the
// scalp normal at the root. Imitator offsets are carried along the strand in these frames, so a
// wisp keeps its cross-section where the skeleton bends. One wisp per invocation.
#define HS_KERNEL_BUFFERS HS_SKELETON_FRAMES_BUFFERS
#include "formation_bindings.glsl"

// Control points and roots are read as vec4 texels (gathered for 8 invocations at once on
// lavapipe): a ControlPointGpu is 2, its position first; a StrandRootGpu 3, its normal second.
vec3 pointAt(uint i) { return texelFetch(controlPoints, int(2u * i)).xyz; }

vec3 tangentAt(uint first, uint j, uint count) {
  uint prev = j == 0u ? 0u : j - 1u;
  uint next = min(j + 1u, count - 1u);
  vec3 d = pointAt(first + next) - pointAt(first + prev);
  float len = length(d);
  return len > 1e-12 ? d / len : vec3(0.0, -1.0, 0.0);
}

void main() {
  uint index = gl_GlobalInvocationID.x;
  if (index >= push.count) return;
  WispGpu wisp = wisps[index];
  uint first = wisp.firstControlPoint;
  uint count = wisp.controlPointCount;

  vec3 tangent = tangentAt(first, 0u, count);
  vec3 surfaceNormal = texelFetch(roots, int(3u * wisp.firstStrand) + 1).xyz;
  vec3 normal = surfaceNormal - dot(surfaceNormal, tangent) * tangent;
  if (dot(normal, normal) < 1e-8) {
    // Strand leaves along the surface normal's line: any perpendicular will do.
    vec3 axis = abs(tangent.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0);
    normal = cross(tangent, axis);
  }
  normal = normalize(normal);
  frames[first] = FrameGpu(vec4(tangent, 0.0), vec4(normal, 0.0), vec4(cross(tangent, normal), 0.0));

  for (uint j = 1u; j < count; ++j) {
    vec3 v1 = pointAt(first + j) - pointAt(first + j - 1u);
    float c1 = dot(v1, v1);
    vec3 nextTangent = tangentAt(first, j, count);
    vec3 reflectedNormal = normal;
    vec3 reflectedTangent = tangent;
    if (c1 > 1e-20) {
      reflectedNormal = normal - (2.0 / c1) * dot(v1, normal) * v1;
      reflectedTangent = tangent - (2.0 / c1) * dot(v1, tangent) * v1;
    }
    vec3 v2 = nextTangent - reflectedTangent;
    float c2 = dot(v2, v2);
    vec3 nextNormal = c2 > 1e-20 ? reflectedNormal - (2.0 / c2) * dot(v2, reflectedNormal) * v2 : reflectedNormal;
    // Re-orthonormalise against drift over long strands.
    nextNormal = normalize(nextNormal - dot(nextNormal, nextTangent) * nextTangent);
    tangent = nextTangent;
    normal = nextNormal;
    frames[first + j] = FrameGpu(vec4(tangent, 0.0), vec4(normal, 0.0), vec4(cross(tangent, normal), 0.0));
  }
}
