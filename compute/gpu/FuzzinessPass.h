// Seeded perturbation of imitator control points inside fuzziness spheres (fuzziness.comp).
#pragma once

#include <vulkan/vulkan.h>

#include "ComputePass.h"

namespace hs::compute {

struct HairBuffers;

class FuzzinessPass {
public:
  FuzzinessPass(const engine::Context& context, const HairBuffers& buffers);
  void record(VkCommandBuffer cmd) const;

private:
  ComputePass mPass;
  std::uint32_t mCount;
};

} // namespace hs::compute
