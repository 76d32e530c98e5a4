#version 460
#extension GL_GOOGLE_include_directive : require
// Every strand's root on the scalp (spiral_roots.glsl). An explicit (imported) strand keeps the
// root it was given, with the patch normal at the wisp's root (u,v). One strand per invocation.
// Layouts with explicit strands use this pass; the fused strand formation places its own roots.
#define HS_KERNEL_BUFFERS HS_SPIRAL_ROOTS_BUFFERS
#include "formation_bindings.glsl"
#include "scalp_patch.glsl"
#include "spiral_roots.glsl"

void main() {
  uint index = gl_GlobalInvocationID.x;
  if (index >= push.count) return;
  StrandGpu strand = strands[index];
  WispGpu wisp = wisps[strand.wisp];
  bool isExplicit = (strand.flags & kStrandExplicit) != 0u;
  StrandRootGpu root =
      spiralRoot(wisp, strand.imitatorIndex, controlPoints[wisp.firstControlPoint].closeness, isExplicit);
  if (isExplicit) root.position.xyz = explicitOffsets[strand.firstPoint].xyz;
  roots[index] = root;
}
