// Places every strand's root on the Archimedes spiral around its wisp's root (spiral_roots.comp).
#pragma once

#include <vulkan/vulkan.h>

#include "ComputePass.h"

namespace hs::compute {

struct HairBuffers;

class SpiralRootsPass {
public:
  SpiralRootsPass(const engine::Context& context, const HairBuffers& buffers);
  void record(VkCommandBuffer cmd) const;

private:
  ComputePass mPass;
  std::uint32_t mCount;
};

} // namespace hs::compute
