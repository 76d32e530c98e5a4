#version 460
#extension GL_GOOGLE_include_directive : require
// Catmull-Rom expansion of every strand into render points (§3.5). Centripetal parameterisation
// (knot spacing |P_i+1 - P_i|^0.5) gives no cusps and no overshoot loops; each segment between
// control points gets samplesPerSegment points, the first of which is the control point itself,
// and the strand ends on its last control point, each on the segment's cubic (catmull_rom.glsl).
// Width is interpolated linearly. One strand per invocation.
#define HS_KERNEL_BUFFERS HS_SPLINE_EXPAND_BUFFERS
#include "formation_bindings.glsl"

#include "catmull_rom.glsl"

void main() {
  uint index = gl_GlobalInvocationID.x;
  if (index >= push.count) return;
  StrandGpu strand = strands[index];
  WispGpu wisp = wisps[strand.wisp];
  uint samples = wisp.samplesPerSegment;
  uint count = strand.pointCount;
  uint base = strand.firstPoint;
  uint out0 = strand.firstRenderPoint;

  for (uint k = 0u; k + 1u < count; ++k) {
    vec4 q1 = strandPoints[base + k];
    vec4 q2 = strandPoints[base + k + 1u];
    vec3 p1 = q1.xyz;
    vec3 p2 = q2.xyz;
    // Missing neighbours at the ends are reflections: P[-1] = 2 P[0] - P[1].
    vec3 p0 = k > 0u ? strandPoints[base + k - 1u].xyz : 2.0 * p1 - p2;
    vec3 p3 = k + 2u < count ? strandPoints[base + k + 2u].xyz : 2.0 * p2 - p1;
    CubicSegment segment =
        catmullRomSegment(p0, p1, p2, p3, knotInterval(p0, p1), knotInterval(p1, p2), knotInterval(p2, p3));
    renderPoints[out0 + k * samples] = q1;
    for (uint m = 1u; m < samples; ++m) {
      float f = float(m) / float(samples);
      renderPoints[out0 + k * samples + m] = vec4(pointOn(segment, f), mix(q1.w, q2.w, f));
    }
  }
  renderPoints[out0 + (count - 1u) * samples] = strandPoints[base + count - 1u];
}
