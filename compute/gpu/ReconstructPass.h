// Skeleton control points from the simulated masses and their detail vectors (reconstruct.comp).
#pragma once

#include <vulkan/vulkan.h>

#include "ComputePass.h"

namespace hs::compute {

struct DynamicsBuffers;
struct HairBuffers;

class ReconstructPass {
public:
  ReconstructPass(const engine::Context& context, const HairBuffers& hair, const DynamicsBuffers& dynamics);
  void record(VkCommandBuffer cmd) const;

private:
  ComputePass mPass;
  std::uint32_t mWispCount;
};

} // namespace hs::compute
