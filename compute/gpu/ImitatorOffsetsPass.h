// Imitator control points from the skeleton plus carried, closeness-scaled root offsets (imitator_offsets.comp).
#pragma once

#include <vulkan/vulkan.h>

#include "ComputePass.h"

namespace hs::compute {

struct HairBuffers;

class ImitatorOffsetsPass {
public:
  ImitatorOffsetsPass(const engine::Context& context, const HairBuffers& buffers);
  void record(VkCommandBuffer cmd) const;

private:
  ComputePass mPass;
  std::uint32_t mCount;
};

} // namespace hs::compute
