#include "DescriptorSet.h"

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "Buffer.h"
#include "Context.h"
#include "VulkanCheck.h"

namespace hs::engine {

namespace {
std::uint64_t texelBytes(VkFormat format) {
  switch (format) {
  case VK_FORMAT_R32G32B32A32_SFLOAT:
  case VK_FORMAT_R32G32B32A32_UINT: return 16;
  case VK_FORMAT_R32_SFLOAT: return 4;
  default: throw std::invalid_argument("texel buffer binding with an unsupported format " + std::to_string(format));
  }
}
} // namespace

DescriptorSet::DescriptorSet(const Context& context, VkDescriptorSetLayout layout,
                             std::span<const BoundBuffer> buffers)
    : mContext(&context) {
  std::uint32_t storage = 0;
  std::uint32_t uniform = 0;
  std::uint32_t texels = 0;
  for (const auto& b : buffers) {
    if (!b.buffer) throw std::invalid_argument("descriptor binding without a buffer");
    switch (b.slot.type) {
    case VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER: ++uniform; break;
    case VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER: {
      ++texels;
      const std::uint64_t elements = b.buffer->size() / texelBytes(b.slot.texelFormat);
      if (elements > context.limits().maxTexelBufferElements)
        throw std::length_error("buffer \"" + b.buffer->name() + "\" holds " + std::to_string(elements) +
                                " texels; this device reads at most " +
                                std::to_string(context.limits().maxTexelBufferElements) + " through one texel buffer");
      break;
    }
    default:
      ++storage;
      checkStorageRange(context, b.buffer->size(), b.buffer->name());
    }
  }
  std::vector<VkDescriptorPoolSize> sizes;
  if (storage) sizes.push_back({VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, storage});
  if (uniform) sizes.push_back({VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, uniform});
  if (texels) sizes.push_back({VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, texels});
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
  mViews.reserve(texels);
  for (std::size_t i = 0; i < buffers.size(); ++i) {
    infos[i] = {buffers[i].buffer->handle(), 0, VK_WHOLE_SIZE};
    writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    writes[i].dstSet = mSet;
    writes[i].dstBinding = buffers[i].slot.binding;
    writes[i].descriptorCount = 1;
    writes[i].descriptorType = buffers[i].slot.type;
    if (buffers[i].slot.type == VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER) {
      VkBufferViewCreateInfo view{VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO};
      view.buffer = buffers[i].buffer->handle();
      view.format = buffers[i].slot.texelFormat;
      view.offset = 0;
      view.range = VK_WHOLE_SIZE;
      mViews.push_back(VK_NULL_HANDLE);
      HS_VK(vkCreateBufferView(context.device(), &view, nullptr, &mViews.back()));
      writes[i].pTexelBufferView = &mViews.back();
    } else {
      writes[i].pBufferInfo = &infos[i];
    }
  }
  vkUpdateDescriptorSets(context.device(), static_cast<std::uint32_t>(writes.size()), writes.data(), 0, nullptr);
}

DescriptorSet::DescriptorSet(DescriptorSet&& other) noexcept
    : mContext(std::exchange(other.mContext, nullptr)), mPool(std::exchange(other.mPool, VK_NULL_HANDLE)),
      mSet(std::exchange(other.mSet, VK_NULL_HANDLE)), mViews(std::move(other.mViews)) {}

DescriptorSet::~DescriptorSet() {
  if (!mContext) return;
  for (VkBufferView view : mViews) vkDestroyBufferView(mContext->device(), view, nullptr);
  vkDestroyDescriptorPool(mContext->device(), mPool, nullptr);
}

} // namespace hs::engine
