// Layout of the bandwidth-floor kernel (bandwidth_copy.comp), shared by C++ and GLSL like
// hair_shared.h: the benchmark's measure of what the device's memory can move.
#ifndef HAIRSKETCH_BANDWIDTH_SHARED_H
#define HAIRSKETCH_BANDWIDTH_SHARED_H

#include "hair_shared.h"

#ifdef __cplusplus
namespace hs::gpu {
#endif

HS_CONST uint kBandwidthWorkgroupSize = 64u;
// Each invocation copies this many vec4, a workgroup's width apart, so neighbouring invocations
// touch neighbouring elements (coalesced on a GPU, one SIMD load on lavapipe).
HS_CONST uint kBandwidthElementsPerInvocation = 16u;

struct BandwidthPush {
  uint count; // vec4 elements
  uint pad0;
  uint pad1;
  uint pad2;
};
HS_SIZE_CHECK(BandwidthPush, 16);

HS_CONST uint kBindingBandwidthSource = 0u;      // vec4[] read
HS_CONST uint kBindingBandwidthDestination = 1u; // vec4[] written

#ifdef __cplusplus
} // namespace hs::gpu
#endif
#endif
