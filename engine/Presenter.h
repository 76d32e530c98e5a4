// The swapchain a window's frames end in: each frame's picture is blitted into the next swapchain
// image, an overlay (the window's panels) is drawn over it in the presenter's render pass, and the
// image is presented; the frame's own commands go in the same submission.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include <vulkan/vulkan.h>

#include "Swapchain.h"

namespace hs::engine {

class Context;

class Presenter {
public:
  // Takes ownership of `surface` (destroyed with the presenter); `size` is the window's framebuffer.
  Presenter(const Context& context, VkSurfaceKHR surface, VkExtent2D size, bool vsync);
  ~Presenter();
  Presenter(const Presenter&) = delete;
  Presenter& operator=(const Presenter&) = delete;

  VkExtent2D extent() const { return mSwapchain->extent(); }
  std::uint32_t imageCount() const { return mSwapchain->imageCount(); }
  // The pass the panels are drawn in, over the blitted picture.
  VkRenderPass renderPass() const { return mRenderPass; }
  // A new swapchain of `size` (after the window was resized).
  void resize(VkExtent2D size);

  struct Presented {
    bool submitted = false; // `frame` ran (and has finished when present() returns)
    bool resize = false;    // the swapchain must be recreated
  };

  // The image a frame shows: w x h, in COLOR_ATTACHMENT_OPTIMAL.
  struct Picture {
    VkImage image = VK_NULL_HANDLE;
    std::uint32_t width = 0;
    std::uint32_t height = 0;
  };

  // One submission per frame: records `frame` (the frame's compute passes and the render), then
  // copies `picture()` (asked for once `frame` is recorded) scaled to the next swapchain image,
  // records `overlay` (the panels) over it and presents it; only the copy waits for the image.
  // Returns when the GPU has finished (one frame in flight). Nothing is submitted when no image
  // could be acquired. An exception from `frame` leaves the presenter unusable (the window ends on
  // it).
  Presented present(const std::function<void(VkCommandBuffer)>& frame, const std::function<Picture()>& picture,
                    const std::function<void(VkCommandBuffer)>& overlay);

private:
  void createRenderPass();
  void createFramebuffers();
  void destroyFramebuffers();

  const Context& mContext;
  VkRenderPass mRenderPass = VK_NULL_HANDLE;
  std::vector<VkFramebuffer> mFramebuffers;
  VkSurfaceKHR mSurface = VK_NULL_HANDLE;
  std::unique_ptr<Swapchain> mSwapchain;
  VkSemaphore mReady = VK_NULL_HANDLE;
  VkSemaphore mDone = VK_NULL_HANDLE;
  VkCommandBuffer mCmd = VK_NULL_HANDLE;
};

} // namespace hs::engine
