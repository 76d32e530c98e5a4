// The Vulkan context: instance, device choice, queue and command pool; see Context.h.
#include "Context.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <sstream>

#include "VulkanCheck.h"

namespace hs::engine {

namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

bool hasLayer(const char* name) {
  std::uint32_t count = 0;
  HS_VK(vkEnumerateInstanceLayerProperties(&count, nullptr));
  std::vector<VkLayerProperties> layers(count);
  HS_VK(vkEnumerateInstanceLayerProperties(&count, layers.data()));
  return std::any_of(layers.begin(), layers.end(),
                     [&](const VkLayerProperties& l) { return std::strcmp(l.layerName, name) == 0; });
}

int typeRank(VkPhysicalDeviceType type) {
  switch (type) {
  case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 4;
  case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 3;
  case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
  case VK_PHYSICAL_DEVICE_TYPE_CPU: return 1;
  default: return 0;
  }
}

std::string lowercase(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool hasDeviceExtension(VkPhysicalDevice device, const char* name) {
  std::uint32_t count = 0;
  HS_VK(vkEnumerateDeviceExtensionProperties(device, nullptr, &count, nullptr));
  std::vector<VkExtensionProperties> extensions(count);
  HS_VK(vkEnumerateDeviceExtensionProperties(device, nullptr, &count, extensions.data()));
  for (const auto& e : extensions)
    if (std::strcmp(e.extensionName, name) == 0) return true;
  return false;
}

// Why a device cannot run this program, or empty if it can.
std::string rejection(VkPhysicalDevice device, std::uint32_t& queueFamily, bool swapchain) {
  if (swapchain && !hasDeviceExtension(device, VK_KHR_SWAPCHAIN_EXTENSION_NAME)) return "no VK_KHR_swapchain";
  VkPhysicalDeviceProperties props{};
  vkGetPhysicalDeviceProperties(device, &props);
  if (props.apiVersion < VK_API_VERSION_1_3) {
    std::ostringstream s;
    s << "Vulkan " << VK_API_VERSION_MAJOR(props.apiVersion) << "." << VK_API_VERSION_MINOR(props.apiVersion)
      << ", 1.3 required";
    return s.str();
  }
  VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &f13};
  vkGetPhysicalDeviceFeatures2(device, &features);
  if (!f13.synchronization2) return "no synchronization2";
  if (!f13.dynamicRendering) return "no dynamic rendering";
  if (!props.limits.timestampComputeAndGraphics) return "no timestamps on compute and graphics queues";

  std::uint32_t count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(device, &count, nullptr);
  std::vector<VkQueueFamilyProperties> families(count);
  vkGetPhysicalDeviceQueueFamilyProperties(device, &count, families.data());
  for (std::uint32_t i = 0; i < count; ++i) {
    const VkQueueFlags need = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
    if ((families[i].queueFlags & need) == need && families[i].timestampValidBits > 0) {
      queueFamily = i;
      return {};
    }
  }
  return "no queue family with graphics, compute and timestamps";
}

} // namespace

Context::Context(const ContextOptions& options)
    : mValidation(options.validation), mInstanceExtensions(options.instanceExtensions), mSwapchain(options.swapchain) {
  try {
    createInstance();
    std::string filter = options.deviceFilter;
    std::string source = options.deviceFilterSource.empty() ? "the device filter" : options.deviceFilterSource;
    if (filter.empty()) {
      if (const char* env = std::getenv("HAIRSKETCH_DEVICE")) filter = env, source = "HAIRSKETCH_DEVICE";
    }
    choosePhysicalDevice(filter, source);
    createDevice();
  } catch (...) {
    // The destructor does not run for a constructor that throws.
    destroy();
    throw;
  }
}

Context::~Context() { destroy(); }

void Context::destroy() {
  if (mDevice) {
    // Unchecked on purpose: this runs in the destructor and while a failed constructor unwinds, where
    // throwing would terminate or hide the first error, and a lost device is torn down all the same.
    vkDeviceWaitIdle(mDevice);
    vkDestroyCommandPool(mDevice, mCommandPool, nullptr);
    vkDestroyDevice(mDevice, nullptr);
  }
  if (mMessenger) {
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(mInstance, "vkDestroyDebugUtilsMessengerEXT"));
    if (destroy) destroy(mInstance, mMessenger, nullptr);
  }
  if (mInstance) vkDestroyInstance(mInstance, nullptr);
  mDevice = VK_NULL_HANDLE;
  mMessenger = VK_NULL_HANDLE;
  mInstance = VK_NULL_HANDLE;
}

void Context::createInstance() {
  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "hairsketch";
  app.applicationVersion = VK_MAKE_API_VERSION(0, 0, 1, 0);
  app.pEngineName = "hairsketch";
  app.apiVersion = VK_API_VERSION_1_3;

  std::vector<const char*> layers;
  std::vector<const char*> extensions;
  if (mValidation) {
    if (!hasLayer(kValidationLayer))
      throw std::runtime_error(std::string("validation requested but ") + kValidationLayer +
                               " is not installed (Debian: apt-get install vulkan-validationlayers)");
    layers.push_back(kValidationLayer);
    extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    extensions.push_back(VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);
  }
  for (const std::string& e : mInstanceExtensions) extensions.push_back(e.c_str());

  VkDebugUtilsMessengerCreateInfoEXT messenger{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  messenger.messageSeverity =
      VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  messenger.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                          VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                          VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  messenger.pfnUserCallback = &Context::debugCallback;
  messenger.pUserData = this;

  const VkValidationFeatureEnableEXT enables[] = {VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
  VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
  features.enabledValidationFeatureCount = 1;
  features.pEnabledValidationFeatures = enables;
  features.pNext = &messenger;

  VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  info.pNext = mValidation ? &features : nullptr;
  info.pApplicationInfo = &app;
  info.enabledLayerCount = static_cast<std::uint32_t>(layers.size());
  info.ppEnabledLayerNames = layers.data();
  info.enabledExtensionCount = static_cast<std::uint32_t>(extensions.size());
  info.ppEnabledExtensionNames = extensions.data();
  const VkResult result = vkCreateInstance(&info, nullptr, &mInstance);
  if (result == VK_ERROR_INCOMPATIBLE_DRIVER)
    throw std::runtime_error("no Vulkan driver found: vkCreateInstance returned VK_ERROR_INCOMPATIBLE_DRIVER "
                             "(install mesa-vulkan-drivers for the CPU driver lavapipe)");
  check(result, "vkCreateInstance");

  if (mValidation) {
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(mInstance, "vkCreateDebugUtilsMessengerEXT"));
    if (!create) throw std::runtime_error("vkCreateDebugUtilsMessengerEXT is not available");
    HS_VK(create(mInstance, &messenger, nullptr, &mMessenger));
  }
}

void Context::choosePhysicalDevice(const std::string& filter, const std::string& filterSource) {
  std::uint32_t count = 0;
  HS_VK(vkEnumeratePhysicalDevices(mInstance, &count, nullptr));
  std::vector<VkPhysicalDevice> devices(count);
  HS_VK(vkEnumeratePhysicalDevices(mInstance, &count, devices.data()));
  if (count == 0)
    throw std::runtime_error("no Vulkan device found (install mesa-vulkan-drivers for the CPU driver lavapipe)");

  int bestRank = -1;
  std::size_t best = 0;
  std::vector<std::uint32_t> families(count, 0);
  for (std::uint32_t i = 0; i < count; ++i) {
    VkPhysicalDeviceProperties props{};
    vkGetPhysicalDeviceProperties(devices[i], &props);
    DeviceCandidate candidate{props.deviceName, false, {}};
    std::string why = rejection(devices[i], families[i], mSwapchain);
    if (why.empty() && !filter.empty() &&
        lowercase(candidate.name).find(lowercase(filter)) == std::string::npos)
      why = "does not match " + filterSource + "=\"" + filter + "\"";
    candidate.verdict = why.empty() ? "usable" : "rejected, " + why;
    mCandidates.push_back(candidate);
    if (why.empty() && typeRank(props.deviceType) > bestRank) {
      bestRank = typeRank(props.deviceType);
      best = i;
    }
  }
  if (bestRank < 0) throw std::runtime_error("no usable Vulkan device:\n" + deviceReportText());

  for (std::size_t i = 0; i < mCandidates.size(); ++i) {
    if (i == best) {
      mCandidates[i].chosen = true;
      mCandidates[i].verdict = "chosen";
    } else if (mCandidates[i].verdict == "usable") {
      mCandidates[i].verdict = "passed over, a discrete or integrated GPU is preferred";
    }
  }
  mPhysicalDevice = devices[best];
  mQueueFamily = families[best];
  vkGetPhysicalDeviceProperties(mPhysicalDevice, &mProperties);
  vkGetPhysicalDeviceMemoryProperties(mPhysicalDevice, &mMemory);
  mDeviceName = mProperties.deviceName;

  VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
  VkPhysicalDeviceSubgroupProperties subgroup{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_PROPERTIES, &driver};
  VkPhysicalDeviceProperties2 props2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &subgroup};
  vkGetPhysicalDeviceProperties2(mPhysicalDevice, &props2);
  mSubgroupSize = subgroup.subgroupSize;
  mDriverName = std::string(driver.driverName) + " " + driver.driverInfo;
}

void Context::createDevice() {
  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queue{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queue.queueFamilyIndex = mQueueFamily;
  queue.queueCount = 1;
  queue.pQueuePriorities = &priority;

  VkPhysicalDeviceFeatures2 available{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
  vkGetPhysicalDeviceFeatures2(mPhysicalDevice, &available);

  VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  f13.synchronization2 = VK_TRUE;
  f13.dynamicRendering = VK_TRUE;
  VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &f13};
  features.features.wideLines = available.features.wideLines;
  mWideLines = available.features.wideLines == VK_TRUE;
  features.features.sampleRateShading = available.features.sampleRateShading;

  VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  info.pNext = &features;
  info.queueCreateInfoCount = 1;
  info.pQueueCreateInfos = &queue;
  const char* swapchain = VK_KHR_SWAPCHAIN_EXTENSION_NAME;
  if (mSwapchain) {
    info.enabledExtensionCount = 1;
    info.ppEnabledExtensionNames = &swapchain;
  }
  HS_VK(vkCreateDevice(mPhysicalDevice, &info, nullptr, &mDevice));
  vkGetDeviceQueue(mDevice, mQueueFamily, 0, &mQueue);

  VkCommandPoolCreateInfo pool{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pool.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pool.queueFamilyIndex = mQueueFamily;
  HS_VK(vkCreateCommandPool(mDevice, &pool, nullptr, &mCommandPool));
}

std::string Context::deviceReportText() const {
  std::ostringstream s;
  for (const auto& c : mCandidates) s << "  " << c.name << ": " << c.verdict << "\n";
  return s.str();
}

std::uint64_t Context::deviceHeapBytes() const {
  VkPhysicalDeviceMemoryProperties memory{};
  vkGetPhysicalDeviceMemoryProperties(mPhysicalDevice, &memory);
  std::uint64_t largest = 0;
  for (std::uint32_t i = 0; i < memory.memoryHeapCount; ++i)
    if (memory.memoryHeaps[i].flags & VK_MEMORY_HEAP_DEVICE_LOCAL_BIT)
      largest = std::max<std::uint64_t>(largest, memory.memoryHeaps[i].size);
  return largest;
}

std::uint32_t Context::findMemoryType(std::uint32_t typeBits, VkMemoryPropertyFlags required,
                                      VkMemoryPropertyFlags preferred) const {
  std::uint32_t fallback = UINT32_MAX;
  for (std::uint32_t i = 0; i < mMemory.memoryTypeCount; ++i) {
    if (!(typeBits & (1u << i))) continue;
    const VkMemoryPropertyFlags flags = mMemory.memoryTypes[i].propertyFlags;
    if ((flags & required) != required) continue;
    if ((flags & preferred) == preferred) return i;
    if (fallback == UINT32_MAX) fallback = i;
  }
  if (fallback == UINT32_MAX) throw std::runtime_error("no Vulkan memory type with the required properties");
  return fallback;
}

VkCommandBuffer Context::allocateCommandBuffer() const {
  VkCommandBufferAllocateInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  info.commandPool = mCommandPool;
  info.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  info.commandBufferCount = 1;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  HS_VK(vkAllocateCommandBuffers(mDevice, &info, &cmd));
  return cmd;
}

void Context::freeCommandBuffer(VkCommandBuffer cmd) const { vkFreeCommandBuffers(mDevice, mCommandPool, 1, &cmd); }

void Context::submitAndWait(VkCommandBuffer cmd) const {
  VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence fence = VK_NULL_HANDLE;
  HS_VK(vkCreateFence(mDevice, &fenceInfo, nullptr, &fence));
  VkCommandBufferSubmitInfo cmdInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  cmdInfo.commandBuffer = cmd;
  VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  submit.commandBufferInfoCount = 1;
  submit.pCommandBufferInfos = &cmdInfo;
  VkResult result = vkQueueSubmit2(mQueue, 1, &submit, fence);
  if (result == VK_SUCCESS) result = vkWaitForFences(mDevice, 1, &fence, VK_TRUE, UINT64_MAX);
  vkDestroyFence(mDevice, fence, nullptr);
  check(result, "vkQueueSubmit2/vkWaitForFences");
}

void Context::submitAndWait(const std::function<void(VkCommandBuffer)>& record) const {
  VkCommandBuffer cmd = allocateCommandBuffer();
  try {
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    HS_VK(vkBeginCommandBuffer(cmd, &begin));
    record(cmd);
    HS_VK(vkEndCommandBuffer(cmd));
    submitAndWait(cmd);
  } catch (...) {
    freeCommandBuffer(cmd);
    throw;
  }
  freeCommandBuffer(cmd);
}

std::size_t Context::validationMessageCount() const {
  std::lock_guard lock(mMessageMutex);
  return mMessages.size();
}

std::vector<std::string> Context::validationMessages() const {
  std::lock_guard lock(mMessageMutex);
  return mMessages;
}

VKAPI_ATTR VkBool32 VKAPI_CALL Context::debugCallback(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                      VkDebugUtilsMessageTypeFlagsEXT,
                                                      const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                      void* user) {
  auto* self = static_cast<Context*>(user);
  const char* level = (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) ? "error" : "warning";
  std::string text = std::string("[vulkan ") + level + "] " + (data->pMessage ? data->pMessage : "");
  std::cerr << text << "\n";
  std::lock_guard lock(self->mMessageMutex);
  self->mMessages.push_back(std::move(text));
  return VK_FALSE;
}

} // namespace hs::engine
