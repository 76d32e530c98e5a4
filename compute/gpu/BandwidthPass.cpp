#include "BandwidthPass.h"

#include <stdexcept>

#include "Context.h"
#include "bandwidth_shared.h"
#include "spirv/bandwidth_copy_comp.h"

namespace hs::compute {

namespace {
constexpr VkDescriptorType kStorage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
const engine::BufferBinding kBindings[] = {{gpu::kBindingBandwidthSource, kStorage},
                                           {gpu::kBindingBandwidthDestination, kStorage}};
constexpr VkBufferUsageFlags kUsage =
    VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;

std::uint32_t elementsOf(const engine::Context& context, std::uint64_t bytes) {
  const std::uint64_t count = bytes / 16u;
  if (count == 0) throw std::invalid_argument("bandwidth copy: at least 16 bytes, got " + std::to_string(bytes));
  engine::checkStorageRange(context, count * 16u, "bandwidth copy buffer");
  return static_cast<std::uint32_t>(count);
}
} // namespace

BandwidthPass::BandwidthPass(const engine::Context& context, std::uint64_t bytes)
    : mCount(elementsOf(context, bytes)),
      mSource(context, std::uint64_t{mCount} * 16u, kUsage, engine::MemoryIntent::Device, "bandwidth source"),
      mDestination(context, std::uint64_t{mCount} * 16u, kUsage, engine::MemoryIntent::Device, "bandwidth destination"),
      mPipeline(context, bandwidth_copy_comp_spv, kBindings, sizeof(gpu::BandwidthPush)),
      mSet(context, mPipeline.setLayout(),
           std::initializer_list<engine::BoundBuffer>{{kBindings[0], &mSource}, {kBindings[1], &mDestination}}) {
  context.submitAndWait([&](VkCommandBuffer cmd) {
    vkCmdFillBuffer(cmd, mSource.handle(), 0, VK_WHOLE_SIZE, 0x3f800000u); // 1.0f everywhere
    vkCmdFillBuffer(cmd, mDestination.handle(), 0, VK_WHOLE_SIZE, 0u);
  });
}

void BandwidthPass::record(VkCommandBuffer cmd) const {
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, mPipeline.pipeline());
  const VkDescriptorSet set = mSet.handle();
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, mPipeline.layout(), 0, 1, &set, 0, nullptr);
  const gpu::BandwidthPush push{mCount, 0, 0, 0};
  vkCmdPushConstants(cmd, mPipeline.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
  vkCmdDispatch(cmd, engine::divideRoundUp(mCount, gpu::kBandwidthWorkgroupSize * gpu::kBandwidthElementsPerInvocation),
                1, 1);
}

} // namespace hs::compute
