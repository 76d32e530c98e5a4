#version 460
#extension GL_GOOGLE_include_directive : require
// Imitator roots on the Archimedes spiral (§3.5, Eqs. 1-4): strand k of a wisp sits at
// theta_k = k * spiralStep, (u,v) = root + c * theta_k * (cos theta_k, sin theta_k), where c is the
// closeness at the root; the point and normal come from the scalp patch. An explicit (imported)
// strand keeps the root it was given, with the patch normal at the wisp's root (u,v). One strand per
// invocation.
#define HS_KERNEL_BUFFERS HS_SPIRAL_ROOTS_BUFFERS
#include "formation_bindings.glsl"
#include "scalp_patch.glsl"

void main() {
  uint index = gl_GlobalInvocationID.x;
  if (index >= push.count) return;
  StrandGpu strand = strands[index];
  WispGpu wisp = wisps[strand.wisp];
  bool isExplicit = (strand.flags & kStrandExplicit) != 0u;
  float closeness = controlPoints[wisp.firstControlPoint].closeness;
  float theta = float(strand.imitatorIndex) * wisp.spiralStep;
  float radius = isExplicit ? 0.0 : closeness * theta;
  vec2 uv = clamp(wisp.rootUV + radius * vec2(cos(theta), sin(theta)), vec2(0.0), vec2(1.0));

  vec3 position, dPdu, dPdv;
  evaluatePatch(uv, position, dPdu, dPdv);
  if (isExplicit) position = explicitOffsets[strand.firstPoint].xyz;
  StrandRootGpu root;
  root.position = vec4(position, 1.0);
  root.normal = vec4(normalize(cross(dPdu, dPdv)), 0.0);
  root.uv = uv;
  root.pad0 = vec2(0.0);
  roots[index] = root;
}
