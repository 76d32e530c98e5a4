// A window's swapchain on the context's one queue: images the finished picture is blitted into
// and presented from. Recreated when the window changes size or the surface reports it out of date.
#pragma once

#include <cstdint>
#include <vector>

#include <vulkan/vulkan.h>

namespace hs::engine {

class Context;

class Swapchain {
public:
  // Throws std::runtime_error if the context's queue cannot present to `surface` (the surface
  // stays the caller's). With `vsync` the FIFO mode; without, MAILBOX or IMMEDIATE where offered.
  Swapchain(const Context& context, VkSurfaceKHR surface, VkExtent2D size, bool vsync);
  ~Swapchain();
  Swapchain(const Swapchain&) = delete;
  Swapchain& operator=(const Swapchain&) = delete;

  // The next image to draw, signalling `ready` when it may be written; false when the swapchain is
  // out of date (call recreate()).
  bool acquire(VkSemaphore ready, std::uint32_t& index);
  // Presents image `index` once `done` is signalled; false when out of date or suboptimal.
  bool present(std::uint32_t index, VkSemaphore done);
  void recreate(VkExtent2D size);

  VkImage image(std::uint32_t index) const { return mImages[index]; }
  VkImageView view(std::uint32_t index) const { return mViews[index]; }
  std::uint32_t imageCount() const { return static_cast<std::uint32_t>(mImages.size()); }
  VkExtent2D extent() const { return mExtent; }
  VkFormat format() const { return mFormat; }
  VkPresentModeKHR presentMode() const { return mPresentMode; }

private:
  void create(VkExtent2D size, VkSwapchainKHR old);
  void destroyViews();

  const Context& mContext;
  VkSurfaceKHR mSurface;
  bool mVsync;
  VkSwapchainKHR mSwapchain = VK_NULL_HANDLE;
  std::vector<VkImage> mImages;
  std::vector<VkImageView> mViews;
  VkExtent2D mExtent{};
  VkFormat mFormat = VK_FORMAT_UNDEFINED;
  VkPresentModeKHR mPresentMode = VK_PRESENT_MODE_FIFO_KHR;
};

} // namespace hs::engine
