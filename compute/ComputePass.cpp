#include "ComputePass.h"

#include <vector>

#include "hair_shared.h"

namespace hs::compute {

std::vector<engine::BufferBinding> ComputePass::slots(std::span<const engine::BoundBuffer> buffers) {
  std::vector<engine::BufferBinding> out;
  for (const auto& b : buffers) out.push_back(b.slot);
  return out;
}

ComputePass::ComputePass(const engine::Context& context, std::span<const std::uint32_t> spirv,
                         std::span<const engine::BoundBuffer> buffers)
    : mPipeline(context, spirv, slots(buffers), sizeof(gpu::FormationPush)),
      mSet(context, mPipeline.setLayout(), buffers) {}

void ComputePass::dispatch(VkCommandBuffer cmd, std::uint32_t count) const {
  if (count == 0) return;
  const gpu::FormationPush push{count, 0, 0, 0};
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, mPipeline.pipeline());
  const VkDescriptorSet set = mSet.handle();
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, mPipeline.layout(), 0, 1, &set, 0, nullptr);
  vkCmdPushConstants(cmd, mPipeline.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
  vkCmdDispatch(cmd, engine::divideRoundUp(count, gpu::kWorkgroupSize), 1, 1);
}

} // namespace hs::compute
