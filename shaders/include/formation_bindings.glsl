// Buffer declarations of the wisp-formation kernels, from the binding indices in hair_shared.h.
// A kernel defines HS_KERNEL_BUFFERS as its list from kernel_bindings.h before including this file.
#ifndef HAIRSKETCH_FORMATION_BINDINGS_GLSL
#define HAIRSKETCH_FORMATION_BINDINGS_GLSL

#extension GL_EXT_control_flow_attributes : require
#include "hair_shared.h"

layout(local_size_x = kWorkgroupSize, local_size_x_id = 0) in; // size: ComputePass::setWorkgroupSize
layout(push_constant) uniform Push { FormationPush push; };

#include "kernel_buffers.glsl"

#endif
