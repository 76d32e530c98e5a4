#version 460
#extension GL_GOOGLE_include_directive : require
// Fuzziness (§3.5, Fig. 5): each imitator control point after the root moves to a random point
// inside a sphere of radius fuzziness * fuzzinessRadius, uniform in volume. The random stream is a
// hash of (wisp seed, imitator index, point index), so a strand never flickers between frames or
// runs. The skeleton strand and explicit (imported) strands are never perturbed. A strand growing
// out of or shrinking into its root between two keys (WispGpu.partialFrom) is then scaled toward
// its root (the strand formation's lengthScale). Then the walk along every strand
// (strand_lengths.glsl): out of the head, segment lengths recorded or kept. One strand per
// invocation.
#define HS_KERNEL_BUFFERS HS_FUZZINESS_BUFFERS
#include "formation_bindings.glsl"
#include "hash.glsl"
#include "head_sdf.glsl"
#include "strand_lengths.glsl"
#include "strand_streams.glsl"

void main() {
  uint index = gl_GlobalInvocationID.x;
  if (index >= push.count) return;
  StrandGpu strand = strands[index];
  WispGpu wisp = wisps[strand.wisp];
  uint first = wisp.firstControlPoint;

  bool perturbed = strand.imitatorIndex != 0u && (strand.flags & kStrandExplicit) == 0u;
  for (uint j = 1u; perturbed && j < wisp.controlPointCount; ++j) {
    float fuzziness = controlPoints[first + j].fuzziness;
    if (fuzziness <= 0.0) continue;
    strandPoints[strand.firstPoint + j].xyz +=
        (fuzziness * wisp.fuzzinessRadius) * fuzzOffsetOf(wisp, strand.imitatorIndex, j);
  }

  if (wisp.partialFrom != 0u && strand.imitatorIndex >= wisp.partialFrom) {
    vec3 root = strandPoints[strand.firstPoint].xyz;
    for (uint j = 1u; j < strand.pointCount; ++j) {
      uint i = strand.firstPoint + j;
      strandPoints[i].xyz = root + wisp.partialScale * (strandPoints[i].xyz - root);
    }
  }

  bool explicitStrand = (strand.flags & kStrandExplicit) != 0u;
  if (push.lengths == kLengthsFree && (push.collide == 0u || explicitStrand)) return;
  for (uint j = 1u; j < strand.pointCount; ++j) {
    uint i = strand.firstPoint + j;
    strandPoints[i].xyz = keptLength(strandPoints[i].xyz, strandPoints[i - 1u].xyz, i, explicitStrand);
  }
}
