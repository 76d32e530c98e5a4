#version 460
#extension GL_GOOGLE_include_directive : require
// Fuzziness (§3.5, Fig. 5): each imitator control point after the root moves to a random point
// inside a sphere of radius fuzziness * fuzzinessRadius, uniform in volume. The random stream is a
// hash of (wisp seed, imitator index, point index), so a strand never flickers between frames or
// runs. The skeleton strand and explicit (imported) strands are never perturbed. One strand per
// invocation.
#define HS_KERNEL_BUFFERS HS_FUZZINESS_BUFFERS
#include "formation_bindings.glsl"
#include "hash.glsl"

void main() {
  uint index = gl_GlobalInvocationID.x;
  if (index >= push.count) return;
  StrandGpu strand = strands[index];
  if (strand.imitatorIndex == 0u || (strand.flags & kStrandExplicit) != 0u) return;
  WispGpu wisp = wisps[strand.wisp];
  uint first = wisp.firstControlPoint;

  uint strandKey = pcgHash(wisp.seed ^ pcgHash(strand.imitatorIndex));
  for (uint j = 1u; j < wisp.controlPointCount; ++j) {
    float fuzziness = controlPoints[first + j].fuzziness;
    if (fuzziness <= 0.0) continue;
    uint h1 = pcgHash(strandKey ^ (j * 0x9E3779B9u));
    uint h2 = pcgHash(h1);
    uint h3 = pcgHash(h2);
    float z = 1.0 - 2.0 * unitFloat(h1);
    float phi = 6.28318530718 * unitFloat(h2);
    float ring = sqrt(max(0.0, 1.0 - z * z));
    vec3 direction = vec3(ring * cos(phi), ring * sin(phi), z);
    float radius = fuzziness * wisp.fuzzinessRadius * pow(unitFloat(h3), 1.0 / 3.0);
    strandPoints[strand.firstPoint + j].xyz += radius * direction;
  }
}
