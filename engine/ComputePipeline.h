// A compute pipeline built from embedded SPIR-V, with its descriptor-set layout (set 0, storage and
// uniform buffers only) and a push-constant range.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <vulkan/vulkan.h>

namespace hs::engine {

class Context;

struct BufferBinding {
  std::uint32_t binding = 0;
  // Storage, uniform, or a uniform texel buffer read with texelFetch, whose view (made by
  // DescriptorSet over the whole buffer) has `texelFormat` (R32G32B32A32_SFLOAT or _UINT, or R32_SFLOAT).
  VkDescriptorType type = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
  VkFormat texelFormat = VK_FORMAT_UNDEFINED;
};

// Owns a VkShaderModule only while the pipeline is created.
VkShaderModule createShaderModule(const Context& context, std::span<const std::uint32_t> spirv);
VkDescriptorSetLayout createSetLayout(const Context& context, std::span<const BufferBinding> bindings,
                                      VkShaderStageFlags stages);

// `specialization` holds the values of the shader's specialization constants 0, 1, ... (32-bit).
class ComputePipeline {
public:
  ComputePipeline(const Context& context, std::span<const std::uint32_t> spirv,
                  std::span<const BufferBinding> bindings, std::uint32_t pushConstantBytes,
                  std::span<const std::uint32_t> specialization = {});
  ~ComputePipeline();
  ComputePipeline(ComputePipeline&& other) noexcept;
  ComputePipeline& operator=(ComputePipeline&&) = delete;
  ComputePipeline(const ComputePipeline&) = delete;
  ComputePipeline& operator=(const ComputePipeline&) = delete;

  VkPipeline pipeline() const { return mPipeline; }
  VkPipelineLayout layout() const { return mLayout; }
  VkDescriptorSetLayout setLayout() const { return mSetLayout; }
  const std::vector<BufferBinding>& bindings() const { return mBindings; }

private:
  const Context* mContext = nullptr;
  std::vector<BufferBinding> mBindings;
  VkDescriptorSetLayout mSetLayout = VK_NULL_HANDLE;
  VkPipelineLayout mLayout = VK_NULL_HANDLE;
  VkPipeline mPipeline = VK_NULL_HANDLE;
};

// Whether `spirv` decorates some constant with SpecId `id` (a specialization constant the pipeline
// can set, such as a workgroup size declared with local_size_x_id).
bool declaresSpecConstant(std::span<const std::uint32_t> spirv, std::uint32_t id);

constexpr std::uint32_t divideRoundUp(std::uint32_t n, std::uint32_t d) { return (n + d - 1) / d; }

} // namespace hs::engine
