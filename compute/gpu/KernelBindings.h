// The host side of shaders/include/kernel_bindings.h: expanded where a pass builds its ComputePass,
// a kernel's list becomes the BoundBuffers it binds, each list entry's `name` being a
// `const engine::Buffer*` in scope there (the pass's buffer of that name). Only a pass's .cpp
// includes this file.
#pragma once

#include <vector>

#include <vulkan/vulkan.h>

#include "DescriptorSet.h"
#include "hair_shared.h"
#include "kernel_bindings.h"
#include "keyframe_shared.h"

#define HS_UNIFORM(slot, Type, name) engine::BoundBuffer{{gpu::slot, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER}, name},
#define HS_BUFFER(slot, access, Type, name) engine::BoundBuffer{{gpu::slot, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}, name},
#define HS_VEC4S(slot, name)                                                                       \
  engine::BoundBuffer{{gpu::slot, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, VK_FORMAT_R32G32B32A32_SFLOAT}, name},
