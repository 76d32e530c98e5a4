// A graphics pipeline for dynamic rendering, from embedded vertex and fragment SPIR-V. Geometry is
// pulled from storage buffers in the vertex shader, or read as vertex attributes where the
// description has vertex bindings.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <vulkan/vulkan.h>

#include "ComputePipeline.h"

namespace hs::engine {

class Context;

struct GraphicsPipelineDesc {
  std::span<const std::uint32_t> vertexSpirv;
  std::span<const std::uint32_t> fragmentSpirv;
  std::span<const BufferBinding> bindings;
  std::uint32_t pushConstantBytes = 0;
  VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  bool primitiveRestart = false; // an index of all ones starts a new strip
  bool dynamicLineWidth = false; // vkCmdSetLineWidth before each draw (needs Context::wideLines())
  std::span<const VkVertexInputBindingDescription> vertexBindings;
  std::span<const VkVertexInputAttributeDescription> vertexAttributes;
  VkCullModeFlags cullMode = VK_CULL_MODE_NONE;
  VkFrontFace frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE; // in framebuffer coordinates
  bool blend = false;       // premultiplied-free "over" blending with source alpha
  bool depthWrite = true;
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
  VkFormat colorFormat = VK_FORMAT_R8G8B8A8_UNORM;
  VkFormat depthFormat = VK_FORMAT_D32_SFLOAT;
};

class GraphicsPipeline {
public:
  GraphicsPipeline(const Context& context, const GraphicsPipelineDesc& desc);
  ~GraphicsPipeline();
  GraphicsPipeline(const GraphicsPipeline&) = delete;
  GraphicsPipeline& operator=(const GraphicsPipeline&) = delete;

  VkPipeline pipeline() const { return mPipeline; }
  VkPipelineLayout layout() const { return mLayout; }
  VkDescriptorSetLayout setLayout() const { return mSetLayout; }

private:
  const Context& mContext;
  VkDescriptorSetLayout mSetLayout = VK_NULL_HANDLE;
  VkPipelineLayout mLayout = VK_NULL_HANDLE;
  VkPipeline mPipeline = VK_NULL_HANDLE;
};

} // namespace hs::engine
