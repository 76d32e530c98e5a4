// The Vulkan context: instance, the chosen physical device, one queue that does compute, graphics
// and transfer, a command pool, and (on request) validation layers with a debug messenger that
// counts every message so tests can fail on any.
#pragma once

#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

namespace hs::engine {

struct ContextOptions {
  bool validation = false;  // VK_LAYER_KHRONOS_validation + synchronization validation
  std::string deviceFilter; // substring of the device name; empty: $HAIRSKETCH_DEVICE, else best
  std::string deviceFilterSource; // where deviceFilter came from, for messages (e.g. "--device")
  // A window's needs: the instance extensions its surface asks for, and VK_KHR_swapchain on the
  // device (a device without it is rejected).
  std::vector<std::string> instanceExtensions;
  bool swapchain = false;
};

struct DeviceCandidate {
  std::string name;
  bool chosen = false;
  std::string verdict; // "chosen", or why it was rejected / passed over
};

class Context {
public:
  explicit Context(const ContextOptions& options = {});
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  VkInstance instance() const { return mInstance; }
  VkPhysicalDevice physicalDevice() const { return mPhysicalDevice; }
  VkDevice device() const { return mDevice; }
  VkQueue queue() const { return mQueue; }
  std::uint32_t queueFamily() const { return mQueueFamily; }
  const VkPhysicalDeviceProperties& properties() const { return mProperties; }
  const VkPhysicalDeviceLimits& limits() const { return mProperties.limits; }
  // Lines wider than a pixel (the wideLines feature, enabled where the device has it).
  bool wideLines() const { return mWideLines; }
  std::uint32_t subgroupSize() const { return mSubgroupSize; }
  const std::string& deviceName() const { return mDeviceName; }
  const std::string& driverName() const { return mDriverName; } // "llvmpipe: Mesa 22.3.6 (LLVM 15.0.6)"
  const std::vector<DeviceCandidate>& deviceReport() const { return mCandidates; }
  std::string deviceReportText() const;

  // Bytes of the largest device-local memory heap (lavapipe: one heap of host memory).
  std::uint64_t deviceHeapBytes() const;

  // Index of a memory type with all of `required` flags, preferring one that also has `preferred`.
  std::uint32_t findMemoryType(std::uint32_t typeBits, VkMemoryPropertyFlags required,
                               VkMemoryPropertyFlags preferred) const;

  // Records a command buffer with `record`, submits it and waits (setup and readback only; per
  // frame work is recorded by the caller into one command buffer it submits itself).
  void submitAndWait(const std::function<void(VkCommandBuffer)>& record) const;
  VkCommandBuffer allocateCommandBuffer() const;
  void freeCommandBuffer(VkCommandBuffer cmd) const;
  void submitAndWait(VkCommandBuffer cmd) const;

  // Validation messages (warnings and errors) seen since creation; printed to stderr as they come.
  std::size_t validationMessageCount() const;
  std::vector<std::string> validationMessages() const;

private:
  static VKAPI_ATTR VkBool32 VKAPI_CALL debugCallback(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                      VkDebugUtilsMessageTypeFlagsEXT types,
                                                      const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                      void* user);
  void createInstance();
  // `filterSource` names where `filter` came from in the message of a device it does not match.
  void choosePhysicalDevice(const std::string& filter, const std::string& filterSource);
  void createDevice();
  void destroy();

  bool mValidation = false;
  bool mWideLines = false;
  std::vector<std::string> mInstanceExtensions;
  bool mSwapchain = false;
  VkInstance mInstance = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT mMessenger = VK_NULL_HANDLE;
  VkPhysicalDevice mPhysicalDevice = VK_NULL_HANDLE;
  VkPhysicalDeviceProperties mProperties{};
  VkPhysicalDeviceMemoryProperties mMemory{};
  std::uint32_t mSubgroupSize = 0;
  std::string mDeviceName;
  std::string mDriverName;
  std::vector<DeviceCandidate> mCandidates;
  VkDevice mDevice = VK_NULL_HANDLE;
  VkQueue mQueue = VK_NULL_HANDLE;
  std::uint32_t mQueueFamily = 0;
  VkCommandPool mCommandPool = VK_NULL_HANDLE;

  mutable std::mutex mMessageMutex;
  std::vector<std::string> mMessages;
};

} // namespace hs::engine
