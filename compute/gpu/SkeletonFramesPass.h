// Rotation-minimising frames along every skeleton strand (skeleton_frames.comp).
#pragma once

#include <vulkan/vulkan.h>

#include "ComputePass.h"

namespace hs::compute {

struct HairBuffers;

class SkeletonFramesPass {
public:
  SkeletonFramesPass(const engine::Context& context, const HairBuffers& buffers);
  void record(VkCommandBuffer cmd) const;

private:
  ComputePass mPass;
  std::uint32_t mCount;
};

} // namespace hs::compute
