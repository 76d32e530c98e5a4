#include "ComputePass.h"

#include <algorithm>
#include <atomic>
#include <string>
#include <stdexcept>

#include "Context.h"
#include "hair_shared.h"

namespace hs::compute {

namespace {
std::atomic<std::uint32_t> gWorkgroupSize{0};

std::uint32_t sizeFor(const engine::Context& context, std::span<const std::uint32_t> spirv, std::uint32_t own) {
  if (!engine::declaresSpecConstant(spirv, 0)) return gpu::kWorkgroupSize;
  const std::uint32_t size = gWorkgroupSize.load() ? gWorkgroupSize.load() : own;
  const std::uint32_t limit =
      std::min(context.limits().maxComputeWorkGroupSize[0], context.limits().maxComputeWorkGroupInvocations);
  if (size > limit)
    throw std::invalid_argument("workgroup size " + std::to_string(size) + " exceeds this device's limit of " +
                                std::to_string(limit) + " (" + context.deviceName() + ")");
  return size;
}
std::vector<std::uint32_t> specialization(std::uint32_t workgroupSize, std::span<const std::uint32_t> constants) {
  std::vector<std::uint32_t> values{workgroupSize};
  values.insert(values.end(), constants.begin(), constants.end());
  return values;
}
} // namespace

void ComputePass::setWorkgroupSize(std::uint32_t size) { gWorkgroupSize.store(size); }
std::uint32_t ComputePass::workgroupSize() {
  const std::uint32_t size = gWorkgroupSize.load();
  return size > 0 ? size : gpu::kWorkgroupSize;
}

std::vector<engine::BufferBinding> ComputePass::slots(std::span<const engine::BoundBuffer> buffers) {
  std::vector<engine::BufferBinding> out;
  for (const auto& b : buffers) out.push_back(b.slot);
  return out;
}

ComputePass::ComputePass(const engine::Context& context, std::span<const std::uint32_t> spirv,
                         std::span<const engine::BoundBuffer> buffers, std::uint32_t pushConstantBytes,
                         std::uint32_t workgroupSize, std::span<const std::uint32_t> constants)
    : mWorkgroupSize(sizeFor(context, spirv, workgroupSize)), mSpecialization(specialization(mWorkgroupSize, constants)),
      mPipeline(context, spirv, slots(buffers), pushConstantBytes, mSpecialization),
      mSet(context, mPipeline.setLayout(), buffers), mPushBytes(pushConstantBytes),
      mMaxGroups(context.limits().maxComputeWorkGroupCount[0]) {}

void ComputePass::dispatch(VkCommandBuffer cmd, std::uint32_t invocations, const void* push,
                           std::uint32_t bytes) const {
  if (bytes != mPushBytes) throw std::logic_error("compute pass dispatched with push constants of the wrong size");
  if (invocations == 0) return;
  const std::uint32_t groups = engine::divideRoundUp(invocations, mWorkgroupSize);
  if (groups > mMaxGroups)
    throw std::length_error("compute dispatch of " + std::to_string(invocations) + " invocations needs " +
                            std::to_string(groups) + " workgroups of " + std::to_string(mWorkgroupSize) +
                            "; this device allows " + std::to_string(mMaxGroups));
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, mPipeline.pipeline());
  const VkDescriptorSet set = mSet.handle();
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, mPipeline.layout(), 0, 1, &set, 0, nullptr);
  if (bytes > 0) vkCmdPushConstants(cmd, mPipeline.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, bytes, push);
  vkCmdDispatch(cmd, groups, 1, 1);
}

} // namespace hs::compute
