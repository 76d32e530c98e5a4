// What every compute pass shares: a pipeline from embedded SPIR-V, its descriptor set over the
// buffers it uses, and a 1D dispatch of `count` invocations with the bounds in push constants.
// Passes own one of these; record() only records, never submits and never places barriers.
#pragma once

#include <cstdint>
#include <span>

#include "ComputePipeline.h"
#include "DescriptorSet.h"

namespace hs::compute {

class ComputePass {
public:
  ComputePass(const engine::Context& context, std::span<const std::uint32_t> spirv,
              std::span<const engine::BoundBuffer> buffers);

  void dispatch(VkCommandBuffer cmd, std::uint32_t count) const;

private:
  static std::vector<engine::BufferBinding> slots(std::span<const engine::BoundBuffer> buffers);

  engine::ComputePipeline mPipeline;
  engine::DescriptorSet mSet;
};

} // namespace hs::compute
