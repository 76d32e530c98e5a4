#version 460
#extension GL_GOOGLE_include_directive : require
// Imitator control points (§3.5): the distance of an imitator's root from the skeleton's root is
// its offset; it is expressed in the skeleton's root frame, carried along the strand in the
// skeleton's frames, and scaled by the closeness at each control point relative to the root's
// (constant closeness keeps the offset distance; rising closeness fans the wisp out, Fig. 2a-c).
// Widths taper from root to tip. An explicit (imported) strand instead places each point from its
// stored offset in the frame of the skeleton control point it follows (hair_shared.h), so it keeps
// its exact shape at rest and follows the skeleton when it moves. One strand per invocation.
#define HS_KERNEL_BUFFERS HS_IMITATOR_OFFSETS_BUFFERS
#include "formation_bindings.glsl"
#include "hash.glsl"
#include "strand_streams.glsl"

void main() {
  uint index = gl_GlobalInvocationID.x;
  if (index >= push.count) return;
  StrandGpu strand = strands[index];
  WispGpu wisp = wisps[strand.wisp];
  uint first = wisp.firstControlPoint;
  uint count = wisp.controlPointCount;

  vec3 rootPosition = roots[index].position.xyz;
  if ((strand.flags & kStrandExplicit) != 0u) {
    uint n = strand.pointCount;
    float invLastExplicit = n > 1u ? 1.0 / float(n - 1u) : 0.0;
    for (uint j = 0u; j < n; ++j) {
      vec4 o = explicitOffsets[strand.firstPoint + j];
      uint s = min(uint(o.w), count - 1u);
      FrameGpu frame = frames[first + s];
      vec3 carried = o.x * frame.normal.xyz + o.y * frame.binormal.xyz + o.z * frame.tangent.xyz;
      vec3 position = j == 0u ? rootPosition : controlPoints[first + s].position.xyz + carried;
      float width = mix(wisp.thicknessRoot, wisp.thicknessTip, float(j) * invLastExplicit) * strand.thicknessScale;
      strandPoints[strand.firstPoint + j] = vec4(position, width);
    }
    return;
  }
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
    float width = mix(wisp.thicknessRoot, wisp.thicknessTip, float(j) * invLast) * widthScaleOf(wisp, strand);
    strandPoints[strand.firstPoint + j] = vec4(position, width);
  }
}
