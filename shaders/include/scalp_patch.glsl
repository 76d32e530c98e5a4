// GLSL evaluation of the 6x6 Catmull-Rom scalp patch; the definition is in compute/geometry/ScalpPatch.h.
// Requires the uniform `scalp` of type ScalpPatchGpu (HS_UNIFORM in kernel_bindings.h).
#ifndef HAIRSKETCH_SCALP_PATCH_GLSL
#define HAIRSKETCH_SCALP_PATCH_GLSL

vec4 catmullRomWeights(float t) {
  float t2 = t * t;
  float t3 = t2 * t;
  return 0.5 * vec4(-t3 + 2.0 * t2 - t, 3.0 * t3 - 5.0 * t2 + 2.0, -3.0 * t3 + 4.0 * t2 + t, t3 - t2);
}

vec4 catmullRomDerivativeWeights(float t) {
  float t2 = t * t;
  return 0.5 * vec4(-3.0 * t2 + 4.0 * t - 1.0, 9.0 * t2 - 10.0 * t, -9.0 * t2 + 8.0 * t + 1.0, 3.0 * t2 - 2.0 * t);
}

vec3 patchControlPoint(int iu, int iv) {
  // Missing neighbours beyond the border are linear extrapolations: P[-1] = 2 P[0] - P[1].
  int cu = clamp(iu, 0, 5);
  int cv = clamp(iv, 0, 5);
  int du = iu < 0 ? 1 : (iu > 5 ? -1 : 0);
  int dv = iv < 0 ? 1 : (iv > 5 ? -1 : 0);
  vec3 p = scalp.controlPoints[cv * 6 + cu].xyz;
  vec3 pu = scalp.controlPoints[cv * 6 + cu + du].xyz;
  vec3 pv = scalp.controlPoints[(cv + dv) * 6 + cu].xyz;
  vec3 puv = scalp.controlPoints[(cv + dv) * 6 + cu + du].xyz;
  float eu = du != 0 ? 1.0 : 0.0;
  float ev = dv != 0 ? 1.0 : 0.0;
  // Bilinear extrapolation: P + eu (P - Pu) + ev (P - Pv) + eu ev (P - Pu - Pv + Puv).
  return p + eu * (p - pu) + ev * (p - pv) + eu * ev * (p - pu - pv + puv);
}

void patchSpan(float x, out int segment, out float t) {
  float s = clamp(x, 0.0, 1.0) * 5.0;
  segment = min(int(floor(s)), 4);
  t = s - float(segment);
}

// Position and the two parametric derivatives (per unit u and v) at (u,v).
void evaluatePatch(vec2 uv, out vec3 position, out vec3 dPdu, out vec3 dPdv) {
  int iu, iv;
  float tu, tv;
  patchSpan(uv.x, iu, tu);
  patchSpan(uv.y, iv, tv);
  vec4 wu = catmullRomWeights(tu);
  vec4 wv = catmullRomWeights(tv);
  vec4 du = catmullRomDerivativeWeights(tu) * 5.0;
  vec4 dv = catmullRomDerivativeWeights(tv) * 5.0;
  position = vec3(0.0);
  dPdu = vec3(0.0);
  dPdv = vec3(0.0);
  [[unroll]] for (int b = 0; b < 4; ++b) {
    [[unroll]] for (int a = 0; a < 4; ++a) {
      vec3 p = patchControlPoint(iu + a - 1, iv + b - 1);
      position += (wu[a] * wv[b]) * p;
      dPdu += (du[a] * wv[b]) * p;
      dPdv += (wu[a] * dv[b]) * p;
    }
  }
}

#endif
