// What the dynamics kernels share: their buffers (the kernel defines HS_KERNEL_BUFFERS as its list
// in kernel_bindings.h first) and the mass chain's frames.
#ifndef HAIRSKETCH_DYNAMICS_BINDINGS_GLSL
#define HAIRSKETCH_DYNAMICS_BINDINGS_GLSL

#include "hair_shared.h"

layout(local_size_x = kWorkgroupSize, local_size_x_id = 0) in; // size: ComputePass::setWorkgroupSize
#include "kernel_buffers.glsl" // the kernel's HS_KERNEL_BUFFERS: HS_DYNAMICS_BUFFERS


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
