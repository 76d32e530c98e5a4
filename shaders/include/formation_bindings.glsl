// Buffer declarations of the wisp-formation kernels, from the binding indices in hair_shared.h.
// A kernel defines HS_KERNEL_BUFFERS as its list from formation_kernels.h before including this file.
#ifndef HAIRSKETCH_FORMATION_BINDINGS_GLSL
#define HAIRSKETCH_FORMATION_BINDINGS_GLSL

#extension GL_EXT_control_flow_attributes : require
#include "hair_shared.h"
#include "formation_kernels.h"

layout(local_size_x = kWorkgroupSize, local_size_x_id = 0) in; // size: ComputePass::setWorkgroupSize
layout(push_constant) uniform Push { FormationPush push; };

// The kernel's buffers, from its list in formation_kernels.h (the host binds the same list).
#define HS_READ readonly
#define HS_WRITE writeonly
#define HS_READ_WRITE
#define HS_PATCH() layout(std140, set = 0, binding = kBindingPatch) uniform ScalpBlock { ScalpPatchGpu scalp; } uScalp;
#define HS_BUFFER(slot, access, Type, name) \
  layout(std430, set = 0, binding = slot) access buffer name##Block { Type name[]; };
HS_KERNEL_BUFFERS

#endif
