// Buffers of the dynamics kernels, from the binding indices in hair_shared.h.
#ifndef HAIRSKETCH_DYNAMICS_BINDINGS_GLSL
#define HAIRSKETCH_DYNAMICS_BINDINGS_GLSL

#include "hair_shared.h"

layout(local_size_x = kWorkgroupSize, local_size_x_id = 0) in; // size: ComputePass::setWorkgroupSize

layout(std430, set = 0, binding = kBindingDynamicsWisps) readonly buffer WispBuffer { WispGpu wisps[]; };
layout(std430, set = 0, binding = kBindingDynamicsMasses) buffer MassBuffer { MassGpu masses[]; };
layout(std430, set = 0, binding = kBindingDynamicsRest) readonly buffer RestBuffer { MassRestGpu rest[]; };
layout(std430, set = 0, binding = kBindingDynamicsRootFrames) readonly buffer RootFrameBuffer { FrameGpu rootFrames[]; };
layout(std140, set = 0, binding = kBindingDynamicsParams) uniform ParamsBlock { DynamicsParamsGpu params; };

struct ChainFrame {
  vec3 t;
  vec3 n;
  vec3 b;
};

ChainFrame rootFrameOf(uint wisp) {
  FrameGpu f = rootFrames[wisp];
  return ChainFrame(f.tangent.xyz, f.normal.xyz, f.binormal.xyz);
}

vec3 fromFrame(ChainFrame f, vec3 local) { return local.x * f.t + local.y * f.n + local.z * f.b; }

// The next frame along the mass chain: tangent along the segment, normal projected from the
// previous frame (compute/prepare/StrandDecomposition.cpp, chainFrames).
ChainFrame advance(ChainFrame f, vec3 from, vec3 to) {
  vec3 d = to - from;
  float len = length(d);
  vec3 t = len > 1e-12 ? d / len : f.t;
  vec3 n = f.n - dot(f.n, t) * t;
  float nLen = length(n);
  n = nLen > 1e-6 ? n / nLen : normalize(cross(f.b, t));
  return ChainFrame(t, n, cross(t, n));
}

#endif
