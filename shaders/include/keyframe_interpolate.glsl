// Key-frame in-betweens (§4.2.3-4.2.4): every node of a track moves from its place at key A toward
// key B by the eased fraction of its axis (slow-in/slow-out only where the direction reverses at
// that key), plus the drag noise, faded to zero on both keys so each key plays back as sketched.
// The root moves in patch (u,v), so it stays on the scalp; closeness, fuzziness and the strand
// widths follow the root's fraction, and where the two keys draw different strand counts the
// strands only one of them has grow out of (or shrink into) their roots by that fraction, and the
// strands' fuzziness and width streams pass from key A's seed and jitter to key B's. Writes the
// hair's skeleton control points and each wisp's root (u,v), widths and partial strands, which the
// formation passes then read. One track per invocation.
//
// The hybrid (HS_KEYFRAME_HYBRID, keyframe_hybrid.comp): the path also becomes the rest state the
// dynamics pull toward. The root mass is put on the path's root and held there; every later mass
// gets the path's node as its shape target and the path's segment as its rest length and rest
// direction (in the wisp's root frame), so growing hair lengthens and a key's new shape is what
// bending returns to. Detail vectors are zero: the masses are the path's nodes.
//
// The head (push.collide): a straight path between two keys can pass through it (a fringe swept
// from one side to the other crosses the forehead), so every node after the root is pushed out of
// the head to the margin the physics keeps, or to its own clearance blended between the two keys
// where that is less. At a key the node is the key's own, already that far out: it is not moved,
// so each key still plays back exactly.
//
// The kernel defines HS_KERNEL_BUFFERS (and HS_KEYFRAME_HYBRID) before including this file.
//
// CPU twin: reference/KeyFrameReference.cpp, interpolateKeyFrames() (and keyFrameTargets()).
#ifndef HAIRSKETCH_KEYFRAME_INTERPOLATE_GLSL
#define HAIRSKETCH_KEYFRAME_INTERPOLATE_GLSL

#include "keyframe_shared.h"
#include "keyframe_easing.glsl"
#include "drag_noise.glsl"

layout(local_size_x = kWorkgroupSize, local_size_x_id = 0) in; // size: ComputePass (per-wisp: kWispWorkgroupSize)
layout(push_constant) uniform Push { KeyFramePush push; };

#include "kernel_buffers.glsl"

#include "scalp_patch.glsl"
#include "head_sdf.glsl"

bool maskBit(uint mask, uint axis) { return ((mask >> axis) & 1u) != 0u; }

// a (1 - f) + b f: exactly a at f = 0 and exactly b at f = 1.
vec3 blend(vec3 a, vec3 b, vec3 f) { return a * (vec3(1.0) - f) + b * f; }

void main() {
  uint track = gl_GlobalInvocationID.x;
  if (track >= push.trackCount) return;
  KeyTransitionGpu k = transitions[push.transition * push.trackCount + track];
  vec3 f = vec3(easedFraction(push.t, maskBit(k.easeStartMask, 0u), maskBit(k.easeEndMask, 0u)),
                easedFraction(push.t, maskBit(k.easeStartMask, 1u), maskBit(k.easeEndMask, 1u)),
                easedFraction(push.t, maskBit(k.easeStartMask, 2u), maskBit(k.easeEndMask, 2u)));
  float fRoot = easedFraction(push.t, k.easeStartMask != 0u, k.easeEndMask != 0u);
  vec2 uv = k.rootUV.xy * (1.0 - fRoot) + k.rootUV.zw * fRoot;
  bool rootMoves = k.rootUV.xy != k.rootUV.zw;
  wisps[track].rootUV = uv;
  wisps[track].thicknessRoot = k.thickness.x * (1.0 - fRoot) + k.thickness.z * fRoot;
  wisps[track].thicknessTip = k.thickness.y * (1.0 - fRoot) + k.thickness.w * fRoot;
  wisps[track].partialFrom = k.strandsA == k.strandsB ? 0u : min(k.strandsA, k.strandsB);
  wisps[track].partialScale = k.strandsA > k.strandsB ? 1.0 - fRoot : fRoot;
  wisps[track].keyed = 1u;
  wisps[track].seed = k.seedA;
  wisps[track].seedB = k.seedB;
  wisps[track].jitterA = k.jitterA;
  wisps[track].jitterB = k.jitterB;
  wisps[track].styleBlend = fRoot;
  float fade = keyFade(push.t);
  uint baseA = push.transition * push.nodesPerKey + k.firstNode;
  uint baseB = baseA + push.nodesPerKey;
#ifdef HS_KEYFRAME_HYBRID
  FrameGpu axes = rootFrames[track];
  vec3 parent = vec3(0.0);
#endif
  for (uint j = 0u; j < k.nodeCount; ++j) {
    ControlPointGpu a = keyNodes[baseA + j];
    ControlPointGpu b = keyNodes[baseB + j];
    vec3 p = blend(a.position.xyz, b.position.xyz, f);
    if (j == 0u && rootMoves) {
      vec3 dPdu, dPdv;
      evaluatePatch(uv, p, dPdu, dPdv);
    }
    p += dragNoise(k.seed, push.firstTrack + track, a.position.w, push.seconds, k.noiseAmplitude) * fade;
    if (push.collide != 0u && j > 0u) {
      float keys = headDistance(a.position.xyz) * (1.0 - fRoot) + headDistance(b.position.xyz) * fRoot;
      p = pushOutOfHead(p, min(push.margin, keys));
    }
    ControlPointGpu c;
    c.position = vec4(p, 1.0);
    c.closeness = a.closeness * (1.0 - fRoot) + b.closeness * fRoot;
    c.fuzziness = a.fuzziness * (1.0 - fRoot) + b.fuzziness * fRoot;
    c.pad0 = 0.0;
    c.pad1 = 0.0;
    controlPoints[k.firstNode + j] = c;
#ifdef HS_KEYFRAME_HYBRID
    uint mass = k.firstNode + j;
    if (j == 0u) {
      masses[mass] = MassGpu(vec4(p, 0.0), vec4(p, 0.0));
      rest[mass] = MassRestGpu(vec4(p, 0.0), vec4(0.0), vec4(0.0));
    } else {
      vec3 d = p - parent;
      float len = length(d);
      vec3 u = len > 1e-12 ? d / len : vec3(0.0);
      vec4 direction = vec4(dot(u, axes.tangent.xyz), dot(u, axes.normal.xyz), dot(u, axes.binormal.xyz), 0.0);
      rest[mass] = MassRestGpu(vec4(p, len), direction, vec4(0.0));
    }
    parent = p;
#endif
  }
}

#endif
