#include "Image.h"

#include <stdexcept>

#include "Barriers.h"
#include "Buffer.h"
#include "Context.h"
#include "VulkanCheck.h"

namespace hs::engine {

namespace {
VkSampleCountFlagBits supportedSamples(const Context& context, VkSampleCountFlagBits wanted) {
  const VkSampleCountFlags ok =
      context.limits().framebufferColorSampleCounts & context.limits().framebufferDepthSampleCounts;
  for (auto s = static_cast<std::uint32_t>(wanted); s > 1; s >>= 1)
    if (ok & s) return static_cast<VkSampleCountFlagBits>(s);
  return VK_SAMPLE_COUNT_1_BIT;
}
} // namespace

Image::Image(const Context& context, std::uint32_t width, std::uint32_t height, VkFormat format,
             VkImageUsageFlags usage, VkSampleCountFlagBits samples, VkImageAspectFlags aspect, std::string name)
    : mContext(context), mFormat(format) {
  VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = format;
  info.extent = {width, height, 1};
  info.mipLevels = 1;
  info.arrayLayers = 1;
  info.samples = samples;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = usage;
  info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  HS_VK(vkCreateImage(context.device(), &info, nullptr, &mImage));

  VkMemoryRequirements req{};
  vkGetImageMemoryRequirements(context.device(), mImage, &req);
  VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  alloc.allocationSize = req.size;
  alloc.memoryTypeIndex = context.findMemoryType(req.memoryTypeBits, 0, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  const VkResult result = vkAllocateMemory(context.device(), &alloc, nullptr, &mMemory);
  if (result != VK_SUCCESS) {
    vkDestroyImage(context.device(), mImage, nullptr);
    throw std::runtime_error("cannot allocate image '" + name + "': " + resultName(result));
  }
  HS_VK(vkBindImageMemory(context.device(), mImage, mMemory, 0));

  // An image only copied to and from (a kept picture) has no view.
  constexpr VkImageUsageFlags kViewed = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT |
                                        VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT |
                                        VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_INPUT_ATTACHMENT_BIT;
  if (!(usage & kViewed)) return;
  VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  view.image = mImage;
  view.viewType = VK_IMAGE_VIEW_TYPE_2D;
  view.format = format;
  view.subresourceRange = {aspect, 0, 1, 0, 1};
  HS_VK(vkCreateImageView(context.device(), &view, nullptr, &mView));
}

Image::~Image() {
  vkDestroyImageView(mContext.device(), mView, nullptr);
  vkDestroyImage(mContext.device(), mImage, nullptr);
  vkFreeMemory(mContext.device(), mMemory, nullptr);
}

void transitionImage(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkImageLayout from,
                     VkImageLayout to, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                     VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess) {
  VkImageMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
  barrier.srcStageMask = srcStage;
  barrier.srcAccessMask = srcAccess;
  barrier.dstStageMask = dstStage;
  barrier.dstAccessMask = dstAccess;
  barrier.oldLayout = from;
  barrier.newLayout = to;
  barrier.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.image = image;
  barrier.subresourceRange = {aspect, 0, 1, 0, 1};
  VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dep.imageMemoryBarrierCount = 1;
  dep.pImageMemoryBarriers = &barrier;
  vkCmdPipelineBarrier2(cmd, &dep);
}

namespace {
constexpr VkImageUsageFlags kCopies = VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
constexpr VkPipelineStageFlags2 kColorStage = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
constexpr VkAccessFlags2 kColorAccess = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT;
constexpr VkPipelineStageFlags2 kDepthStages =
    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
constexpr VkAccessFlags2 kDepthAccess =
    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT;
// Whatever read the images last before they are written again: the render itself, a window's blit,
// a readback or a kept background's copy.
constexpr VkPipelineStageFlags2 kLastReads =
    VK_PIPELINE_STAGE_2_COPY_BIT | VK_PIPELINE_STAGE_2_BLIT_BIT;

// Copies the whole of `from` (TRANSFER_SRC) into `to` (TRANSFER_DST); same size, format and samples.
void copyWhole(VkCommandBuffer cmd, VkImage from, VkImage to, VkImageAspectFlags aspect, std::uint32_t w,
               std::uint32_t h) {
  VkImageCopy region{};
  region.srcSubresource = {aspect, 0, 0, 1};
  region.dstSubresource = {aspect, 0, 0, 1};
  region.extent = {w, h, 1};
  vkCmdCopyImage(cmd, from, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, to, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
}
} // namespace

OffscreenTarget::OffscreenTarget(const Context& context, std::uint32_t width, std::uint32_t height,
                                 VkSampleCountFlagBits samples, bool keepable)
    : mContext(context), mWidth(width), mHeight(height), mSamples(supportedSamples(context, samples)),
      mColor(context, width, height, kColorFormat,
             VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                 (keepable || mSamples == VK_SAMPLE_COUNT_1_BIT ? kCopies : 0),
             mSamples, VK_IMAGE_ASPECT_COLOR_BIT, "colour"),
      mDepth(context, width, height, kDepthFormat,
             VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | (keepable ? kCopies : 0),
             mSamples,
             VK_IMAGE_ASPECT_DEPTH_BIT, "depth"),
      mResolve(context, width, height, kColorFormat, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | kCopies,
               VK_SAMPLE_COUNT_1_BIT, VK_IMAGE_ASPECT_COLOR_BIT, "resolved colour") {
  if (keepable) {
    mKeptColor.emplace(context, width, height, kColorFormat, kCopies, mSamples, VK_IMAGE_ASPECT_COLOR_BIT,
                       "kept colour");
    mKeptDepth.emplace(context, width, height, kDepthFormat, kCopies, mSamples, VK_IMAGE_ASPECT_DEPTH_BIT,
                       "kept depth");
  }
}

void OffscreenTarget::beginRendering(VkCommandBuffer cmd, const float clearColor[4]) const {
  transitionImage(cmd, mColor.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                  VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, kColorStage | kLastReads, 0, kColorStage, kColorAccess);
  transitionImage(cmd, mResolve.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                  VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, kColorStage | kLastReads, 0, kColorStage, kColorAccess);
  transitionImage(cmd, mDepth.handle(), VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                  VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, kDepthStages | kLastReads, 0, kDepthStages, kDepthAccess);

  VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  color.imageView = mColor.view();
  color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  color.clearValue.color = {{clearColor[0], clearColor[1], clearColor[2], clearColor[3]}};
  if (mSamples != VK_SAMPLE_COUNT_1_BIT) {
    color.resolveMode = VK_RESOLVE_MODE_AVERAGE_BIT;
    color.resolveImageView = mResolve.view();
    color.resolveImageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    // The samples are kept only when they may become a background.
    color.storeOp = keepable() ? VK_ATTACHMENT_STORE_OP_STORE : VK_ATTACHMENT_STORE_OP_DONT_CARE;
  }
  VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  depth.imageView = mDepth.view();
  depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  depth.storeOp = VK_ATTACHMENT_STORE_OP_STORE; // kept, copied out, or drawn on again
  depth.clearValue.depthStencil = {1.0f, 0};
  beginRenderingWith(cmd, color, depth);
}

void OffscreenTarget::copyDepthTo(VkCommandBuffer cmd, VkBuffer buffer) const {
  if (mSamples != VK_SAMPLE_COUNT_1_BIT) throw std::logic_error("copyDepthTo: the target is multisampled");
  transitionImage(cmd, mDepth.handle(), VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                  VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, kDepthStages, kDepthAccess, VK_PIPELINE_STAGE_2_COPY_BIT,
                  VK_ACCESS_2_TRANSFER_READ_BIT);
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_DEPTH_BIT, 0, 0, 1};
  region.imageExtent = {mWidth, mHeight, 1};
  vkCmdCopyImageToBuffer(cmd, mDepth.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer, 1, &region);
  transitionImage(cmd, mDepth.handle(), VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                  VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT,
                  VK_ACCESS_2_TRANSFER_READ_BIT, kDepthStages, kDepthAccess);
}

GraphicsPipelineDesc OffscreenTarget::pipelineDesc(std::span<const std::uint32_t> vertexSpirv,
                                                   std::span<const std::uint32_t> fragmentSpirv,
                                                   std::span<const BufferBinding> bindings,
                                                   VkSampleCountFlagBits samples) {
  GraphicsPipelineDesc desc;
  desc.vertexSpirv = vertexSpirv;
  desc.fragmentSpirv = fragmentSpirv;
  desc.bindings = bindings;
  desc.samples = samples;
  desc.colorFormat = kColorFormat;
  desc.depthFormat = kDepthFormat;
  return desc;
}

void OffscreenTarget::continueRendering(VkCommandBuffer cmd) const {
  // The first scope's writes before this one's loads.
  memoryBarrier(cmd, kColorStage | kDepthStages, kColorAccess | kDepthAccess, kColorStage | kDepthStages,
                kColorAccess | kDepthAccess);
  beginRenderingLoaded(cmd);
}

void OffscreenTarget::beginRenderingLoaded(VkCommandBuffer cmd) const {
  VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  color.imageView = mColor.view();
  color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  color.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
  color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  if (mSamples != VK_SAMPLE_COUNT_1_BIT) {
    color.resolveMode = VK_RESOLVE_MODE_AVERAGE_BIT;
    color.resolveImageView = mResolve.view();
    color.resolveImageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  }
  VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  depth.imageView = mDepth.view();
  depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  depth.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
  depth.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  beginRenderingWith(cmd, color, depth);
}

void OffscreenTarget::beginRenderingWith(VkCommandBuffer cmd, const VkRenderingAttachmentInfo& color,
                                         const VkRenderingAttachmentInfo& depth) const {
  VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
  info.renderArea = {{0, 0}, {mWidth, mHeight}};
  info.layerCount = 1;
  info.colorAttachmentCount = 1;
  info.pColorAttachments = &color;
  info.pDepthAttachment = &depth;
  vkCmdBeginRendering(cmd, &info);

  VkViewport viewport{0.0f, 0.0f, static_cast<float>(mWidth), static_cast<float>(mHeight), 0.0f, 1.0f};
  VkRect2D scissor{{0, 0}, {mWidth, mHeight}};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
}

void OffscreenTarget::endRendering(VkCommandBuffer cmd) const { vkCmdEndRendering(cmd); }

void OffscreenTarget::blitPictureFrom(VkCommandBuffer cmd, const OffscreenTarget& drawn) const {
  const VkImage from = drawn.pictureImage(), to = pictureImage();
  transitionImage(cmd, from, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                  VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, kColorStage, kColorAccess, VK_PIPELINE_STAGE_2_BLIT_BIT,
                  VK_ACCESS_2_TRANSFER_READ_BIT);
  transitionImage(cmd, to, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                  kColorStage | kLastReads, 0, VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
  VkImageBlit blit{};
  blit.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  blit.srcOffsets[1] = {static_cast<std::int32_t>(drawn.mWidth), static_cast<std::int32_t>(drawn.mHeight), 1};
  blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  blit.dstOffsets[1] = {static_cast<std::int32_t>(mWidth), static_cast<std::int32_t>(mHeight), 1};
  vkCmdBlitImage(cmd, from, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, to, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit,
                 VK_FILTER_LINEAR);
  transitionImage(cmd, to, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                  VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                  kColorStage, kColorAccess);
  transitionImage(cmd, from, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                  VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_BLIT_BIT, 0, kColorStage, kColorAccess);
}

void OffscreenTarget::keepBackground(VkCommandBuffer cmd) {
  if (!keepable()) throw std::logic_error("keepBackground: the target was not made keepable");
  transitionImage(cmd, mColor.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                  VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, kColorStage, kColorAccess, VK_PIPELINE_STAGE_2_COPY_BIT,
                  VK_ACCESS_2_TRANSFER_READ_BIT);
  transitionImage(cmd, mDepth.handle(), VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                  VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, kDepthStages, kDepthAccess, VK_PIPELINE_STAGE_2_COPY_BIT,
                  VK_ACCESS_2_TRANSFER_READ_BIT);
  for (const Image* kept : {&*mKeptColor, &*mKeptDepth})
    transitionImage(cmd, kept->handle(),
                    kept == &*mKeptColor ? VK_IMAGE_ASPECT_COLOR_BIT : VK_IMAGE_ASPECT_DEPTH_BIT,
                    VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT, 0,
                    VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
  copyWhole(cmd, mColor.handle(), mKeptColor->handle(), VK_IMAGE_ASPECT_COLOR_BIT, mWidth, mHeight);
  copyWhole(cmd, mDepth.handle(), mKeptDepth->handle(), VK_IMAGE_ASPECT_DEPTH_BIT, mWidth, mHeight);
  for (const Image* kept : {&*mKeptColor, &*mKeptDepth})
    transitionImage(cmd, kept->handle(),
                    kept == &*mKeptColor ? VK_IMAGE_ASPECT_COLOR_BIT : VK_IMAGE_ASPECT_DEPTH_BIT,
                    VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                    VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                    VK_ACCESS_2_TRANSFER_READ_BIT);
  // Back to where endRendering() left it (single-sampled, mColor is the picture).
  transitionImage(cmd, mColor.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                  VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT,
                  VK_ACCESS_2_TRANSFER_READ_BIT, kColorStage, kColorAccess);
  mHasBackground = true;
}

void OffscreenTarget::beginRenderingOver(VkCommandBuffer cmd) const {
  if (!mHasBackground) throw std::logic_error("beginRenderingOver: no background was kept");
  transitionImage(cmd, mColor.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                  VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, kColorStage | kLastReads, 0,
                  VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
  transitionImage(cmd, mDepth.handle(), VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                  VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, kDepthStages | kLastReads, 0, VK_PIPELINE_STAGE_2_COPY_BIT,
                  VK_ACCESS_2_TRANSFER_WRITE_BIT);
  copyWhole(cmd, mKeptColor->handle(), mColor.handle(), VK_IMAGE_ASPECT_COLOR_BIT, mWidth, mHeight);
  copyWhole(cmd, mKeptDepth->handle(), mDepth.handle(), VK_IMAGE_ASPECT_DEPTH_BIT, mWidth, mHeight);
  transitionImage(cmd, mColor.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                  VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT,
                  VK_ACCESS_2_TRANSFER_WRITE_BIT, kColorStage, kColorAccess);
  transitionImage(cmd, mDepth.handle(), VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                  VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT,
                  VK_ACCESS_2_TRANSFER_WRITE_BIT, kDepthStages, kDepthAccess);
  if (mSamples != VK_SAMPLE_COUNT_1_BIT)
    transitionImage(cmd, mResolve.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                    VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, kColorStage | kLastReads, 0, kColorStage,
                    kColorAccess);
  beginRenderingLoaded(cmd);
}

std::vector<std::uint8_t> OffscreenTarget::readPixels() const {
  const VkDeviceSize bytes = VkDeviceSize{mWidth} * mHeight * 4;
  Buffer readback(mContext, bytes, 0, MemoryIntent::Readback, "picture readback");
  // Single-sample rendering draws straight into mColor; multisampled rendering resolves into mResolve.
  const VkImage source = mSamples == VK_SAMPLE_COUNT_1_BIT ? mColor.handle() : mResolve.handle();
  mContext.submitAndWait([&](VkCommandBuffer cmd) {
    transitionImage(cmd, source, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                    VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                    VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                    VK_ACCESS_2_TRANSFER_READ_BIT);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {mWidth, mHeight, 1};
    vkCmdCopyImageToBuffer(cmd, source, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback.handle(), 1, &region);
    // Left as rendering left it: a window may present the same picture again without drawing it.
    transitionImage(cmd, source, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                    VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT,
                    VK_ACCESS_2_TRANSFER_READ_BIT, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                    VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
  });
  std::vector<std::uint8_t> pixels(bytes);
  readback.read(pixels.data(), pixels.size());
  return pixels;
}

} // namespace hs::engine
