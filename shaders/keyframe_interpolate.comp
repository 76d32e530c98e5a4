#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_control_flow_attributes : require
// Key-frame in-betweens (§4.2.3-4.2.4): every node of a matched wisp moves from its position at key
// A toward key B by the eased fraction of its axis (slow-in/slow-out only where the direction
// reverses at that key), plus the drag noise, faded to zero on both keys so each key plays back as
// sketched. One transition (wisp) per invocation.
//
// CPU twin: compute/reference/KeyFrameReference.cpp, interpolateKeyFrames().
#include "keyframe_shared.h"
#include "keyframe_easing.glsl"
#include "drag_noise.glsl"

layout(local_size_x = kWorkgroupSize) in;
layout(push_constant) uniform Push { KeyFramePush push; };

layout(std430, set = 0, binding = kBindingKeyTransitions) readonly buffer Transitions { KeyTransitionGpu transitions[]; };
layout(std430, set = 0, binding = kBindingKeyFrom) readonly buffer KeyFrom { vec4 keyFrom[]; };
layout(std430, set = 0, binding = kBindingKeyTo) readonly buffer KeyTo { vec4 keyTo[]; };
layout(std430, set = 0, binding = kBindingKeyOut) writeonly buffer KeyOut { vec4 keyOut[]; };

bool maskBit(uint mask, uint axis) { return ((mask >> axis) & 1u) != 0u; }

void main() {
  uint wisp = gl_GlobalInvocationID.x;
  if (wisp >= push.transitionCount) return;
  KeyTransitionGpu k = transitions[wisp];
  vec3 f = vec3(easedFraction(push.t, maskBit(k.easeStartMask, 0u), maskBit(k.easeEndMask, 0u)),
                easedFraction(push.t, maskBit(k.easeStartMask, 1u), maskBit(k.easeEndMask, 1u)),
                easedFraction(push.t, maskBit(k.easeStartMask, 2u), maskBit(k.easeEndMask, 2u)));
  float fade = keyFade(push.t);
  for (uint j = 0u; j < k.nodeCount; ++j) {
    uint node = k.firstNode + j;
    vec4 a = keyFrom[node];
    vec3 b = keyTo[node].xyz;
    vec3 p = a.xyz + (b - a.xyz) * f;
    p += dragNoise(k.seed, wisp, a.w, push.seconds, k.noiseAmplitude) * fade;
    keyOut[node] = vec4(p, a.w);
  }
}
