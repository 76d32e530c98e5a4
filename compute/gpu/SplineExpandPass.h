// Centripetal Catmull-Rom expansion of every strand into render points (spline_expand.comp).
#pragma once

#include <vulkan/vulkan.h>

#include "ComputePass.h"

namespace hs::compute {

struct HairBuffers;

class SplineExpandPass {
public:
  SplineExpandPass(const engine::Context& context, const HairBuffers& buffers);
  void record(VkCommandBuffer cmd) const;

private:
  ComputePass mPass;
  std::uint32_t mCount;
};

} // namespace hs::compute
