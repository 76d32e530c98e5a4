#include "ComputePass.h"

#include <stdexcept>

#include "hair_shared.h"

namespace hs::compute {

std::vector<engine::BufferBinding> ComputePass::slots(std::span<const engine::BoundBuffer> buffers) {
  std::vector<engine::BufferBinding> out;
  for (const auto& b : buffers) out.push_back(b.slot);
  return out;
}

ComputePass::ComputePass(const engine::Context& context, std::span<const std::uint32_t> spirv,
                         std::span<const engine::BoundBuffer> buffers, std::uint32_t pushConstantBytes)
    : mPipeline(context, spirv, slots(buffers), pushConstantBytes), mSet(context, mPipeline.setLayout(), buffers),
      mPushBytes(pushConstantBytes) {}

void ComputePass::dispatch(VkCommandBuffer cmd, std::uint32_t invocations, const void* push,
                           std::uint32_t bytes) const {
  if (bytes != mPushBytes) throw std::logic_error("compute pass dispatched with push constants of the wrong size");
  if (invocations == 0) return;
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, mPipeline.pipeline());
  const VkDescriptorSet set = mSet.handle();
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, mPipeline.layout(), 0, 1, &set, 0, nullptr);
  if (bytes > 0) vkCmdPushConstants(cmd, mPipeline.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, bytes, push);
  vkCmdDispatch(cmd, engine::divideRoundUp(invocations, gpu::kWorkgroupSize), 1, 1);
}

} // namespace hs::compute
