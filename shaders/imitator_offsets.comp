#version 460
#extension GL_GOOGLE_include_directive : require
// Imitator control points (§3.5): the distance of an imitator's root from the skeleton's root is
// its offset; it is expressed in the skeleton's root frame, carried along the strand in the
// skeleton's frames, and scaled by the closeness at each control point relative to the root's
// (constant closeness keeps the offset distance; rising closeness fans the wisp out, Fig. 2a-c).
// Widths taper from root to tip. One strand per invocation.
#define HS_USE_FRAMES
#define HS_USE_STRAND_POINTS
#include "formation_bindings.glsl"

void main() {
  uint index = gl_GlobalInvocationID.x;
  if (index >= push.count) return;
  StrandGpu strand = strands[index];
  WispGpu wisp = wisps[strand.wisp];
  uint first = wisp.firstControlPoint;
  uint count = wisp.controlPointCount;

  vec3 rootPosition = roots[index].position.xyz;
  vec3 offset = rootPosition - roots[wisp.firstStrand].position.xyz;
  FrameGpu rootFrame = frames[first];
  float alongNormal = dot(offset, rootFrame.normal.xyz);
  float alongBinormal = dot(offset, rootFrame.binormal.xyz);
  float alongTangent = dot(offset, rootFrame.tangent.xyz);
  float rootCloseness = controlPoints[first].closeness;
  float invLast = count > 1u ? 1.0 / float(count - 1u) : 0.0;

  for (uint j = 0u; j < count; ++j) {
    ControlPointGpu cp = controlPoints[first + j];
    FrameGpu frame = frames[first + j];
    float spread = rootCloseness > 0.0 ? cp.closeness / rootCloseness : 1.0;
    vec3 carried = alongNormal * frame.normal.xyz + alongBinormal * frame.binormal.xyz + alongTangent * frame.tangent.xyz;
    // The root itself stays exactly where the spiral put it, on the scalp.
    vec3 position = j == 0u ? rootPosition : cp.position.xyz + spread * carried;
    float width = mix(wisp.thicknessRoot, wisp.thicknessTip, float(j) * invLast) * strand.thicknessScale;
    strandPoints[strand.firstPoint + j] = vec4(position, width);
  }
}
