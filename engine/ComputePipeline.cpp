#include "ComputePipeline.h"

#include <utility>

#include "Context.h"
#include "VulkanCheck.h"

namespace hs::engine {

VkShaderModule createShaderModule(const Context& context, std::span<const std::uint32_t> spirv) {
  VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  info.codeSize = spirv.size_bytes();
  info.pCode = spirv.data();
  VkShaderModule module = VK_NULL_HANDLE;
  HS_VK(vkCreateShaderModule(context.device(), &info, nullptr, &module));
  return module;
}

VkDescriptorSetLayout createSetLayout(const Context& context, std::span<const BufferBinding> bindings,
                                      VkShaderStageFlags stages) {
  std::vector<VkDescriptorSetLayoutBinding> layoutBindings;
  for (const auto& b : bindings) {
    VkDescriptorSetLayoutBinding lb{};
    lb.binding = b.binding;
    lb.descriptorType = b.type;
    lb.descriptorCount = 1;
    lb.stageFlags = stages;
    layoutBindings.push_back(lb);
  }
  VkDescriptorSetLayoutCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  info.bindingCount = static_cast<std::uint32_t>(layoutBindings.size());
  info.pBindings = layoutBindings.data();
  VkDescriptorSetLayout layout = VK_NULL_HANDLE;
  HS_VK(vkCreateDescriptorSetLayout(context.device(), &info, nullptr, &layout));
  return layout;
}

ComputePipeline::ComputePipeline(const Context& context, std::span<const std::uint32_t> spirv,
                                 std::span<const BufferBinding> bindings, std::uint32_t pushConstantBytes,
                                 std::span<const std::uint32_t> specialization)
    : mContext(&context), mBindings(bindings.begin(), bindings.end()) {
  mSetLayout = createSetLayout(context, bindings, VK_SHADER_STAGE_COMPUTE_BIT);

  VkPushConstantRange range{VK_SHADER_STAGE_COMPUTE_BIT, 0, pushConstantBytes};
  VkPipelineLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layoutInfo.setLayoutCount = 1;
  layoutInfo.pSetLayouts = &mSetLayout;
  layoutInfo.pushConstantRangeCount = pushConstantBytes > 0 ? 1 : 0;
  layoutInfo.pPushConstantRanges = &range;
  HS_VK(vkCreatePipelineLayout(context.device(), &layoutInfo, nullptr, &mLayout));

  VkShaderModule module = createShaderModule(context, spirv);
  VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  info.stage.module = module;
  info.stage.pName = "main";
  std::vector<VkSpecializationMapEntry> entries;
  for (std::uint32_t i = 0; i < specialization.size(); ++i)
    entries.push_back({i, i * static_cast<std::uint32_t>(sizeof(std::uint32_t)), sizeof(std::uint32_t)});
  const VkSpecializationInfo specializationInfo{static_cast<std::uint32_t>(entries.size()), entries.data(),
                                                specialization.size_bytes(), specialization.data()};
  if (!specialization.empty()) info.stage.pSpecializationInfo = &specializationInfo;
  info.layout = mLayout;
  const VkResult result = vkCreateComputePipelines(context.device(), VK_NULL_HANDLE, 1, &info, nullptr, &mPipeline);
  vkDestroyShaderModule(context.device(), module, nullptr);
  check(result, "vkCreateComputePipelines");
}

bool declaresSpecConstant(std::span<const std::uint32_t> spirv, std::uint32_t id) {
  constexpr std::uint32_t kOpDecorate = 71, kDecorationSpecId = 1;
  // Instructions start after the 5-word header; each gives its word count in the high half-word.
  for (std::size_t i = 5; i < spirv.size();) {
    const std::uint32_t words = spirv[i] >> 16, opcode = spirv[i] & 0xffffu;
    if (words == 0) break;
    if (opcode == kOpDecorate && words >= 4 && i + 3 < spirv.size() && spirv[i + 2] == kDecorationSpecId &&
        spirv[i + 3] == id)
      return true;
    i += words;
  }
  return false;
}

ComputePipeline::ComputePipeline(ComputePipeline&& other) noexcept
    : mContext(std::exchange(other.mContext, nullptr)), mBindings(std::move(other.mBindings)),
      mSetLayout(std::exchange(other.mSetLayout, VK_NULL_HANDLE)),
      mLayout(std::exchange(other.mLayout, VK_NULL_HANDLE)),
      mPipeline(std::exchange(other.mPipeline, VK_NULL_HANDLE)) {}

ComputePipeline::~ComputePipeline() {
  if (!mContext) return;
  vkDestroyPipeline(mContext->device(), mPipeline, nullptr);
  vkDestroyPipelineLayout(mContext->device(), mLayout, nullptr);
  vkDestroyDescriptorSetLayout(mContext->device(), mSetLayout, nullptr);
}

} // namespace hs::engine
