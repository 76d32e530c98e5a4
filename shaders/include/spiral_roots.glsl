// Imitator roots on the Archimedes spiral (§3.5, Eqs. 1-4): strand k of a wisp sits at
// theta_k = k * spiralStep, (u,v) = root + c * theta_k * (cos theta_k, sin theta_k), where c is the
// closeness at the root; the point and normal come from the scalp patch. Shared by spiral_roots.comp
// and strand_formation.comp, which places its own strand's root. Requires hair_shared.h and
// scalp_patch.glsl.
//
// CPU twin: reference/FormationReference.cpp, spiralRoots().
#ifndef HAIRSKETCH_SPIRAL_ROOTS_GLSL
#define HAIRSKETCH_SPIRAL_ROOTS_GLSL

// The root of imitator `imitatorIndex` of `wisp` (0: the skeleton) on the patch, given the
// closeness at the wisp's root. An explicit strand's (u,v) is the wisp's root: its own root
// position is the caller's.
StrandRootGpu spiralRoot(WispGpu wisp, uint imitatorIndex, float closeness, bool isExplicit) {
  float theta = float(imitatorIndex) * wisp.spiralStep;
  float radius = isExplicit ? 0.0 : closeness * theta;
  vec2 uv = clamp(wisp.rootUV + radius * vec2(cos(theta), sin(theta)), vec2(0.0), vec2(1.0));
  vec3 position, dPdu, dPdv;
  evaluatePatch(uv, position, dPdu, dPdv);
  StrandRootGpu root;
  root.position = vec4(position, 1.0);
  root.normal = vec4(normalize(cross(dPdu, dPdv)), 0.0);
  root.uv = uv;
  root.pad0 = vec2(0.0);
  return root;
}

#endif
