// Every VkResult is checked: a failure throws with the call's name and the result's name.
#pragma once

#include <stdexcept>
#include <string>

#include <vulkan/vulkan.h>

namespace hs::engine {

class VulkanError : public std::runtime_error {
public:
  VulkanError(const char* call, VkResult result);
  VkResult result() const { return mResult; }

private:
  VkResult mResult;
};

const char* resultName(VkResult result);

inline void check(VkResult result, const char* call) {
  if (result != VK_SUCCESS) throw VulkanError(call, result);
}

} // namespace hs::engine

// HS_VK(vkCreateBuffer(...)) throws "vkCreateBuffer failed: VK_ERROR_OUT_OF_DEVICE_MEMORY".
#define HS_VK(call) ::hs::engine::check((call), #call)
