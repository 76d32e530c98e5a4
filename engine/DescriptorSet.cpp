#include "DescriptorSet.h"

#include <stdexcept>
#include <utility>
#include <vector>

#include "Buffer.h"
#include "Context.h"
#include "VulkanCheck.h"

namespace hs::engine {

DescriptorSet::DescriptorSet(const Context& context, VkDescriptorSetLayout layout,
                             std::span<const BoundBuffer> buffers)
    : mContext(&context) {
  std::uint32_t storage = 0;
  std::uint32_t uniform = 0;
  for (const auto& b : buffers) {
    if (!b.buffer) throw std::invalid_argument("descriptor binding without a buffer");
    (b.slot.type == VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER ? uniform : storage) += 1;
    if (b.slot.type == VK_DESCRIPTOR_TYPE_STORAGE_BUFFER) checkStorageRange(context, b.buffer->size(), b.buffer->name());
  }
  std::vector<VkDescriptorPoolSize> sizes;
  if (storage) sizes.push_back({VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, storage});
  if (uniform) sizes.push_back({VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, uniform});
  VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  poolInfo.maxSets = 1;
  poolInfo.poolSizeCount = static_cast<std::uint32_t>(sizes.size());
  poolInfo.pPoolSizes = sizes.data();
  HS_VK(vkCreateDescriptorPool(context.device(), &poolInfo, nullptr, &mPool));

  VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  alloc.descriptorPool = mPool;
  alloc.descriptorSetCount = 1;
  alloc.pSetLayouts = &layout;
  HS_VK(vkAllocateDescriptorSets(context.device(), &alloc, &mSet));

  std::vector<VkDescriptorBufferInfo> infos(buffers.size());
  std::vector<VkWriteDescriptorSet> writes(buffers.size());
  for (std::size_t i = 0; i < buffers.size(); ++i) {
    infos[i] = {buffers[i].buffer->handle(), 0, VK_WHOLE_SIZE};
    writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    writes[i].dstSet = mSet;
    writes[i].dstBinding = buffers[i].slot.binding;
    writes[i].descriptorCount = 1;
    writes[i].descriptorType = buffers[i].slot.type;
    writes[i].pBufferInfo = &infos[i];
  }
  vkUpdateDescriptorSets(context.device(), static_cast<std::uint32_t>(writes.size()), writes.data(), 0, nullptr);
}

DescriptorSet::DescriptorSet(DescriptorSet&& other) noexcept
    : mContext(std::exchange(other.mContext, nullptr)), mPool(std::exchange(other.mPool, VK_NULL_HANDLE)),
      mSet(std::exchange(other.mSet, VK_NULL_HANDLE)) {}

DescriptorSet::~DescriptorSet() {
  if (mContext) vkDestroyDescriptorPool(mContext->device(), mPool, nullptr);
}

} // namespace hs::engine
