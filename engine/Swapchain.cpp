// The window's swapchain: creation, recreation on resize, acquire and present; see Swapchain.h.
#include "Swapchain.h"

#include <algorithm>
#include <stdexcept>

#include "Context.h"
#include "VulkanCheck.h"

namespace hs::engine {

Swapchain::Swapchain(const Context& context, VkSurfaceKHR surface, VkExtent2D size, bool vsync)
    : mContext(context), mSurface(surface), mVsync(vsync) {
  VkBool32 supported = VK_FALSE;
  HS_VK(vkGetPhysicalDeviceSurfaceSupportKHR(context.physicalDevice(), context.queueFamily(), surface, &supported));
  if (!supported)
    throw std::runtime_error("the Vulkan device '" + context.deviceName() + "' cannot present to this window");
  create(size, VK_NULL_HANDLE);
}

Swapchain::~Swapchain() {
  destroyViews();
  if (mSwapchain) vkDestroySwapchainKHR(mContext.device(), mSwapchain, nullptr);
}

void Swapchain::destroyViews() {
  for (VkImageView v : mViews) vkDestroyImageView(mContext.device(), v, nullptr);
  mViews.clear();
}

void Swapchain::create(VkExtent2D size, VkSwapchainKHR old) {
  const VkPhysicalDevice gpu = mContext.physicalDevice();
  VkSurfaceCapabilitiesKHR caps{};
  HS_VK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(gpu, mSurface, &caps));

  std::uint32_t count = 0;
  HS_VK(vkGetPhysicalDeviceSurfaceFormatsKHR(gpu, mSurface, &count, nullptr));
  std::vector<VkSurfaceFormatKHR> formats(count);
  HS_VK(vkGetPhysicalDeviceSurfaceFormatsKHR(gpu, mSurface, &count, formats.data()));
  if (formats.empty()) throw std::runtime_error("the window's surface offers no image format");
  // The picture is RGBA8 UNORM with its colours already display-ready: keep them as they are.
  VkSurfaceFormatKHR chosen = formats.front();
  for (const auto& f : formats)
    if ((f.format == VK_FORMAT_B8G8R8A8_UNORM || f.format == VK_FORMAT_R8G8B8A8_UNORM) &&
        f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) {
      chosen = f;
      break;
    }

  HS_VK(vkGetPhysicalDeviceSurfacePresentModesKHR(gpu, mSurface, &count, nullptr));
  std::vector<VkPresentModeKHR> modes(count);
  HS_VK(vkGetPhysicalDeviceSurfacePresentModesKHR(gpu, mSurface, &count, modes.data()));
  mPresentMode = VK_PRESENT_MODE_FIFO_KHR; // always offered
  if (!mVsync)
    for (VkPresentModeKHR wanted : {VK_PRESENT_MODE_MAILBOX_KHR, VK_PRESENT_MODE_IMMEDIATE_KHR})
      if (std::find(modes.begin(), modes.end(), wanted) != modes.end()) {
        mPresentMode = wanted;
        break;
      }

  VkExtent2D extent = caps.currentExtent;
  if (extent.width == UINT32_MAX) {
    extent.width = std::clamp(size.width, caps.minImageExtent.width, caps.maxImageExtent.width);
    extent.height = std::clamp(size.height, caps.minImageExtent.height, caps.maxImageExtent.height);
  }
  std::uint32_t images = caps.minImageCount + 1;
  if (caps.maxImageCount > 0) images = std::min(images, caps.maxImageCount);
  const VkImageUsageFlags usage = VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
  if ((caps.supportedUsageFlags & usage) != usage)
    throw std::runtime_error("the window's surface images cannot be copied into and drawn on");

  VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
  info.surface = mSurface;
  info.minImageCount = images;
  info.imageFormat = chosen.format;
  info.imageColorSpace = chosen.colorSpace;
  info.imageExtent = extent;
  info.imageArrayLayers = 1;
  info.imageUsage = usage;
  info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.preTransform = caps.currentTransform;
  info.compositeAlpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
  for (VkCompositeAlphaFlagBitsKHR mode : {VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR, VK_COMPOSITE_ALPHA_INHERIT_BIT_KHR,
                                           VK_COMPOSITE_ALPHA_PRE_MULTIPLIED_BIT_KHR,
                                           VK_COMPOSITE_ALPHA_POST_MULTIPLIED_BIT_KHR})
    if (caps.supportedCompositeAlpha & mode) {
      info.compositeAlpha = mode;
      break;
    }
  info.presentMode = mPresentMode;
  info.clipped = VK_TRUE;
  info.oldSwapchain = old;
  VkSwapchainKHR created = VK_NULL_HANDLE;
  HS_VK(vkCreateSwapchainKHR(mContext.device(), &info, nullptr, &created));
  destroyViews();
  if (old) vkDestroySwapchainKHR(mContext.device(), old, nullptr);
  mSwapchain = created;
  mFormat = chosen.format;
  mExtent = extent;
  HS_VK(vkGetSwapchainImagesKHR(mContext.device(), mSwapchain, &count, nullptr));
  mImages.resize(count);
  HS_VK(vkGetSwapchainImagesKHR(mContext.device(), mSwapchain, &count, mImages.data()));
  for (VkImage image : mImages) {
    VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    view.image = image;
    view.viewType = VK_IMAGE_VIEW_TYPE_2D;
    view.format = mFormat;
    view.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    VkImageView v = VK_NULL_HANDLE;
    HS_VK(vkCreateImageView(mContext.device(), &view, nullptr, &v));
    mViews.push_back(v);
  }
}

void Swapchain::recreate(VkExtent2D size) {
  HS_VK(vkDeviceWaitIdle(mContext.device()));
  create(size, mSwapchain);
}

bool Swapchain::acquire(VkSemaphore ready, std::uint32_t& index) {
  const VkResult r = vkAcquireNextImageKHR(mContext.device(), mSwapchain, UINT64_MAX, ready, VK_NULL_HANDLE, &index);
  if (r == VK_ERROR_OUT_OF_DATE_KHR) return false;
  // Suboptimal still gave an image: use it, and let present() report that the swapchain is stale.
  if (r != VK_SUBOPTIMAL_KHR) check(r, "vkAcquireNextImageKHR");
  return true;
}

bool Swapchain::present(std::uint32_t index, VkSemaphore done) {
  VkPresentInfoKHR info{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
  info.waitSemaphoreCount = 1;
  info.pWaitSemaphores = &done;
  info.swapchainCount = 1;
  info.pSwapchains = &mSwapchain;
  info.pImageIndices = &index;
  const VkResult r = vkQueuePresentKHR(mContext.queue(), &info);
  if (r == VK_ERROR_OUT_OF_DATE_KHR || r == VK_SUBOPTIMAL_KHR) return false;
  check(r, "vkQueuePresentKHR");
  return true;
}

} // namespace hs::engine
