// Data layouts of the key-frame kernels (keyframe_interpolate.comp, keyframe_hybrid.comp; §4.2.3-4.2.4),
// shared by the C++ host and GLSL like hair_shared.h, whose types and macros it uses.
#ifndef HAIRSKETCH_KEYFRAME_SHARED_H
#define HAIRSKETCH_KEYFRAME_SHARED_H

#include "hair_shared.h"

#ifdef __cplusplus
namespace hs::gpu {
#endif

// One track (a wisp followed over the keys, docs/keyframes.md) over one transition, from key A to
// key B; both keys hold the track's nodeCount nodes at keyNodes[key * nodesPerKey + firstNode ..].
// firstNode is also where the track's skeleton control points start in the hair buffers.
struct KeyTransitionGpu {
  uint firstNode;
  uint nodeCount;
  uint easeStartMask;    // bit 0, 1, 2 = x, y, z: slow-in at key A on that axis (directionReverses)
  uint easeEndMask;      // bit 0, 1, 2 = x, y, z: slow-out at key B on that axis
  uint seed;             // drag-noise stream
  float noiseAmplitude;  // drag-noise amplitude at the tip, scene units
  uint strandsA;         // the track's strand count at key A (skeleton included)...
  uint strandsB;         // ...and at key B: the strands between grow out of or shrink into their roots
  vec4 rootUV;           // xy: the root's patch (u,v) at key A, zw: at key B
  vec4 thickness;        // strand width at the root and the tip at key A (xy) and at key B (zw)
  uint seedA;            // the wisp's seed (fuzziness and width streams) at key A...
  uint seedB;            // ...and at key B
  float jitterA;         // the wisp's thickness jitter at key A...
  float jitterB;         // ...and at key B
};
HS_SIZE_CHECK(KeyTransitionGpu, 80);

struct KeyFramePush {
  uint trackCount;
  uint transition;   // key A's index; transitions[transition * trackCount + track]
  uint nodesPerKey;  // nodes of one key in keyNodes (= skeleton control points of the hair)
  float t;           // fraction of the transition in [0,1]: 0 = key A, 1 = key B
  float seconds;     // timeline time, for the drag noise (continuous across keys)
  uint firstTrack;   // the first track's index in the whole hairstyle (a batch's), for the drag noise
  float margin;      // nodes after the root end at least this far outside the head (collide = 1)...
  uint collide;      // ...or as far out as their keys put them, where that is less (keyframe_interpolate.comp)
};
HS_SIZE_CHECK(KeyFramePush, 32);

HS_CONST uint kBindingKeyPatch = 0u;         // uniform ScalpPatchGpu
HS_CONST uint kBindingKeyTransitions = 1u;   // KeyTransitionGpu[]
HS_CONST uint kBindingKeyNodes = 2u;         // ControlPointGpu[] of every key; position.w = along in [0,1]
HS_CONST uint kBindingKeyControlPoints = 3u; // ControlPointGpu[] skeleton control points, written
HS_CONST uint kBindingKeyWisps = 4u;         // WispGpu[]: rootUV written
HS_CONST uint kBindingKeySdfGrid = 5u;       // uniform GridGpu: the head distance grid
HS_CONST uint kBindingKeySdfCells = 6u;      // vec4 texels, 2 per cell

// The hybrid (keyframe_hybrid.comp) binds these as well: the path becomes the masses' rest state.
HS_CONST uint kBindingKeyMasses = 7u;        // MassGpu[]: root masses placed on the path
HS_CONST uint kBindingKeyRest = 8u;          // MassRestGpu[]: targets, rest lengths and directions
HS_CONST uint kBindingKeyRootFrames = 9u;    // FrameGpu[] per track

#ifdef __cplusplus
} // namespace hs::gpu
#endif
#endif
