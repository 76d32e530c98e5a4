#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_control_flow_attributes : require
// The device's bandwidth floor: a plain copy of vec4, destination = source, so every byte is read
// once and written once. The benchmark compares each pass's compulsory traffic against it.
#include "bandwidth_shared.h"

layout(local_size_x = kBandwidthWorkgroupSize) in;
layout(push_constant) uniform Push { BandwidthPush push; };
layout(std430, set = 0, binding = kBindingBandwidthSource) readonly buffer Source { vec4 source[]; };
layout(std430, set = 0, binding = kBindingBandwidthDestination) writeonly buffer Destination { vec4 destination[]; };

void main() {
  uint base = gl_WorkGroupID.x * (kBandwidthWorkgroupSize * kBandwidthElementsPerInvocation) + gl_LocalInvocationID.x;
  [[unroll]] for (uint k = 0u; k < kBandwidthElementsPerInvocation; ++k) {
    uint i = base + k * kBandwidthWorkgroupSize;
    if (i < push.count) destination[i] = source[i];
  }
}
