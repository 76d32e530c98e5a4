// One descriptor set of buffers, from a pool of its own: a pass builds it once in its constructor
// from the buffers it reads and writes. A uniform texel buffer gets a view of its binding's texel
// format over the whole buffer, owned by the set.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <vulkan/vulkan.h>

#include "ComputePipeline.h"

namespace hs::engine {

class Buffer;
class Context;

struct BoundBuffer {
  BufferBinding slot;
  const Buffer* buffer = nullptr;
};

class DescriptorSet {
public:
  DescriptorSet(const Context& context, VkDescriptorSetLayout layout, std::span<const BoundBuffer> buffers);
  ~DescriptorSet();
  DescriptorSet(DescriptorSet&& other) noexcept;
  DescriptorSet& operator=(DescriptorSet&&) = delete;
  DescriptorSet(const DescriptorSet&) = delete;
  DescriptorSet& operator=(const DescriptorSet&) = delete;

  VkDescriptorSet handle() const { return mSet; }

private:
  const Context* mContext = nullptr;
  VkDescriptorPool mPool = VK_NULL_HANDLE;
  VkDescriptorSet mSet = VK_NULL_HANDLE;
  std::vector<VkBufferView> mViews;
};

} // namespace hs::engine
