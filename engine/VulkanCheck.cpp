#include "VulkanCheck.h"

#include <string_view>

namespace hs::engine {

namespace {
std::string callName(const char* call) {
  std::string_view s(call);
  return std::string(s.substr(0, s.find('(')));
}
} // namespace

VulkanError::VulkanError(const char* call, VkResult result)
    : std::runtime_error(callName(call) + " failed: " + resultName(result)), mResult(result) {}

const char* resultName(VkResult result) {
  switch (result) {
#define HS_CASE(x) case x: return #x
    HS_CASE(VK_SUCCESS);
    HS_CASE(VK_NOT_READY);
    HS_CASE(VK_TIMEOUT);
    HS_CASE(VK_EVENT_SET);
    HS_CASE(VK_EVENT_RESET);
    HS_CASE(VK_INCOMPLETE);
    HS_CASE(VK_ERROR_OUT_OF_HOST_MEMORY);
    HS_CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY);
    HS_CASE(VK_ERROR_INITIALIZATION_FAILED);
    HS_CASE(VK_ERROR_DEVICE_LOST);
    HS_CASE(VK_ERROR_MEMORY_MAP_FAILED);
    HS_CASE(VK_ERROR_LAYER_NOT_PRESENT);
    HS_CASE(VK_ERROR_EXTENSION_NOT_PRESENT);
    HS_CASE(VK_ERROR_FEATURE_NOT_PRESENT);
    HS_CASE(VK_ERROR_INCOMPATIBLE_DRIVER);
    HS_CASE(VK_ERROR_TOO_MANY_OBJECTS);
    HS_CASE(VK_ERROR_FORMAT_NOT_SUPPORTED);
    HS_CASE(VK_ERROR_FRAGMENTED_POOL);
    HS_CASE(VK_ERROR_UNKNOWN);
    HS_CASE(VK_ERROR_OUT_OF_POOL_MEMORY);
    HS_CASE(VK_ERROR_INVALID_EXTERNAL_HANDLE);
    HS_CASE(VK_ERROR_FRAGMENTATION);
    HS_CASE(VK_ERROR_SURFACE_LOST_KHR);
    HS_CASE(VK_ERROR_NATIVE_WINDOW_IN_USE_KHR);
    HS_CASE(VK_SUBOPTIMAL_KHR);
    HS_CASE(VK_ERROR_OUT_OF_DATE_KHR);
    HS_CASE(VK_ERROR_VALIDATION_FAILED_EXT);
#undef HS_CASE
  default: return "VK_RESULT_UNKNOWN";
  }
}

} // namespace hs::engine
