// Declares the buffers of the kernel being compiled from its list in kernel_bindings.h: the kernel
// defines HS_KERNEL_BUFFERS as that list before including this file (the host binds the same list).
#ifndef HAIRSKETCH_KERNEL_BUFFERS_GLSL
#define HAIRSKETCH_KERNEL_BUFFERS_GLSL

#include "kernel_bindings.h"

#define HS_READ readonly
#define HS_WRITE writeonly
#define HS_READ_WRITE
#define HS_UNIFORM(slot, Type, name) layout(std140, set = 0, binding = slot) uniform name##Block { Type name; };
#define HS_VEC4S(slot, name) layout(set = 0, binding = slot) uniform samplerBuffer name;
#define HS_BUFFER(slot, access, Type, name) \
  layout(std430, set = 0, binding = slot) access buffer name##Block { Type name[]; };
HS_KERNEL_BUFFERS

#endif
