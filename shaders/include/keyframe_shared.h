// Data layouts of the key-frame interpolation kernel (keyframe_interpolate.comp, §4.2.3-4.2.4),
// shared by the C++ host and GLSL like hair_shared.h, whose types and macros it uses.
#ifndef HAIRSKETCH_KEYFRAME_SHARED_H
#define HAIRSKETCH_KEYFRAME_SHARED_H

#include "hair_shared.h"

#ifdef __cplusplus
namespace hs::gpu {
#endif

// One matched wisp between key A and key B, both resampled to nodeCount nodes (MassSampling):
// its nodes are keyFrom/keyTo/keyOut[firstNode .. +nodeCount).
struct KeyTransitionGpu {
  uint firstNode;
  uint nodeCount;
  uint easeStartMask;    // bit 0, 1, 2 = x, y, z: slow-in at key A on that axis (directionReverses)
  uint easeEndMask;      // bit 0, 1, 2 = x, y, z: slow-out at key B on that axis
  uint seed;             // drag-noise stream of the wisp
  float noiseAmplitude;  // drag-noise amplitude at the tip, scene units
  uint pad0;
  uint pad1;
};
HS_SIZE_CHECK(KeyTransitionGpu, 32);

struct KeyFramePush {
  uint transitionCount;
  float t;        // fraction of the transition in [0,1]: 0 = key A, 1 = key B
  float seconds;  // timeline time, for the drag noise (continuous across keys)
  uint pad0;
};
HS_SIZE_CHECK(KeyFramePush, 16);

HS_CONST uint kBindingKeyTransitions = 0u; // KeyTransitionGpu[]
HS_CONST uint kBindingKeyFrom = 1u;        // vec4[] node positions at key A; w = along in [0,1]
HS_CONST uint kBindingKeyTo = 2u;          // vec4[] node positions at key B
HS_CONST uint kBindingKeyOut = 3u;         // vec4[] interpolated positions; w copied from key A

#ifdef __cplusplus
} // namespace hs::gpu
#endif
#endif
