// A 2D image with its memory and one view, and an offscreen target built from them: multisampled
// colour and depth, resolved into a single-sample colour image that can be copied back to the host.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "GraphicsPipeline.h"

namespace hs::engine {

class Context;

class Image {
public:
  Image(const Context& context, std::uint32_t width, std::uint32_t height, VkFormat format,
        VkImageUsageFlags usage, VkSampleCountFlagBits samples, VkImageAspectFlags aspect, std::string name);
  ~Image();
  Image(const Image&) = delete;
  Image& operator=(const Image&) = delete;

  VkImage handle() const { return mImage; }
  VkImageView view() const { return mView; } // VK_NULL_HANDLE for an image that is only copied
  VkFormat format() const { return mFormat; }

private:
  const Context& mContext;
  VkImage mImage = VK_NULL_HANDLE;
  VkDeviceMemory mMemory = VK_NULL_HANDLE;
  VkImageView mView = VK_NULL_HANDLE;
  VkFormat mFormat = VK_FORMAT_UNDEFINED;
};

// Layout transition of a whole single-mip image (synchronization2).
void transitionImage(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkImageLayout from,
                     VkImageLayout to, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                     VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess);

class OffscreenTarget {
public:
  static constexpr VkFormat kColorFormat = VK_FORMAT_R8G8B8A8_UNORM;
  static constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;
  // A pipeline drawing into such a target at `samples` per pixel: the shaders, their bindings and
  // the target's formats (the rest as GraphicsPipelineDesc's defaults).
  static GraphicsPipelineDesc pipelineDesc(std::span<const std::uint32_t> vertexSpirv,
                                           std::span<const std::uint32_t> fragmentSpirv,
                                           std::span<const BufferBinding> bindings, VkSampleCountFlagBits samples);

  // `samples` is clamped to what the device supports for colour and depth. With `keepable`, a
  // picture can be kept as the background of later pictures (keepBackground()).
  OffscreenTarget(const Context& context, std::uint32_t width, std::uint32_t height, VkSampleCountFlagBits samples,
                  bool keepable = false);

  std::uint32_t width() const { return mWidth; }
  std::uint32_t height() const { return mHeight; }
  VkSampleCountFlagBits samples() const { return mSamples; }

  // Transitions the images and begins dynamic rendering with a clear; endRendering() resolves.
  void beginRendering(VkCommandBuffer cmd, const float clearColor[4]) const;
  void endRendering(VkCommandBuffer cmd) const;
  // Between endRendering() and continueRendering() of a single-sample target: copies the depth
  // image into `buffer` (a float per pixel, rows top to bottom) for compute passes to read, and
  // leaves it as it was.
  void copyDepthTo(VkCommandBuffer cmd, VkBuffer buffer) const;
  // Begins rendering again on the colour and depth as the last endRendering() left them.
  void continueRendering(VkCommandBuffer cmd) const;

  // A keepable target can draw more over a picture without drawing it all again (a stroke growing
  // under the pen over a scene at rest). keepBackground(), recorded after endRendering(), copies
  // the picture's samples and depth aside; beginRenderingOver() copies them back and begins
  // rendering on them, so what is drawn next is depth-tested against the kept picture.
  bool keepable() const { return mKeptColor.has_value(); }
  void keepBackground(VkCommandBuffer cmd);
  bool hasBackground() const { return mHasBackground; }
  // The picture drawn since is not kept: there is no background until keepBackground() again.
  void forgetBackground() { mHasBackground = false; }
  void beginRenderingOver(VkCommandBuffer cmd) const;
  // The single-sample image holding the finished picture, in COLOR_ATTACHMENT_OPTIMAL after
  // endRendering() (usable as a transfer source: a window blits it to its swapchain image).
  VkImage pictureImage() const { return mSamples == VK_SAMPLE_COUNT_1_BIT ? mColor.handle() : mResolve.handle(); }
  // After `drawn`'s endRendering(): its picture scaled to this target's size (linear filtering)
  // becomes this target's picture, left in COLOR_ATTACHMENT_OPTIMAL as endRendering() leaves it
  // (`drawn`'s too); this target's depth and kept background are not touched.
  void blitPictureFrom(VkCommandBuffer cmd, const OffscreenTarget& drawn) const;
  // Copies the resolved image to host memory, RGBA8, rows top to bottom (waits for the device);
  // the image is left in COLOR_ATTACHMENT_OPTIMAL.
  std::vector<std::uint8_t> readPixels() const;

private:
  void beginRenderingWith(VkCommandBuffer cmd, const VkRenderingAttachmentInfo& color,
                          const VkRenderingAttachmentInfo& depth) const;
  // Begins rendering on the colour and depth as they are (loaded, stored, samples resolved).
  void beginRenderingLoaded(VkCommandBuffer cmd) const;

  const Context& mContext;
  std::uint32_t mWidth;
  std::uint32_t mHeight;
  VkSampleCountFlagBits mSamples;
  Image mColor;
  Image mDepth;
  Image mResolve;
  std::optional<Image> mKeptColor; // with `keepable`: the kept picture's samples and depth
  std::optional<Image> mKeptDepth;
  bool mHasBackground = false;
};

} // namespace hs::engine
