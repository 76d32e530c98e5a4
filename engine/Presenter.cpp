#include "Presenter.h"

#include "Context.h"
#include "Image.h"
#include "VulkanCheck.h"

namespace hs::engine {

Presenter::Presenter(const Context& context, VkSurfaceKHR surface, VkExtent2D size, bool vsync)
    : mContext(context), mSurface(surface) {
  mSwapchain = std::make_unique<Swapchain>(context, mSurface, size, vsync);
  VkSemaphoreCreateInfo semaphore{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  HS_VK(vkCreateSemaphore(context.device(), &semaphore, nullptr, &mReady));
  HS_VK(vkCreateSemaphore(context.device(), &semaphore, nullptr, &mDone));
  mCmd = context.allocateCommandBuffer();
  createRenderPass();
  createFramebuffers();
}

Presenter::~Presenter() {
  vkDeviceWaitIdle(mContext.device());
  destroyFramebuffers();
  vkDestroyRenderPass(mContext.device(), mRenderPass, nullptr);
  mContext.freeCommandBuffer(mCmd);
  vkDestroySemaphore(mContext.device(), mReady, nullptr);
  vkDestroySemaphore(mContext.device(), mDone, nullptr);
  mSwapchain.reset();
  vkDestroySurfaceKHR(mContext.instance(), mSurface, nullptr);
}

void Presenter::resize(VkExtent2D size) {
  destroyFramebuffers();
  mSwapchain->recreate(size);
  createFramebuffers();
}

Presenter::Presented Presenter::present(const std::function<void(VkCommandBuffer)>& frame,
                                       const std::function<Picture()>& shown,
                                       const std::function<void(VkCommandBuffer)>& overlay) {
  std::uint32_t index = 0;
  if (!mSwapchain->acquire(mReady, index)) return {false, true};
  HS_VK(vkResetCommandBuffer(mCmd, 0));
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  HS_VK(vkBeginCommandBuffer(mCmd, &begin));
  if (frame) frame(mCmd);
  const Picture shownPicture = shown();
  const VkImage picture = shownPicture.image;
  const std::uint32_t w = shownPicture.width, h = shownPicture.height;
  const VkImage target = mSwapchain->image(index);
  transitionImage(mCmd, picture, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                          VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                          VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_BLIT_BIT,
                          VK_ACCESS_2_TRANSFER_READ_BIT);
  transitionImage(mCmd, target, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                          VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_BLIT_BIT, 0,
                          VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
  const VkExtent2D e = mSwapchain->extent();
  VkImageBlit blit{};
  blit.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  blit.srcOffsets[1] = {static_cast<std::int32_t>(w), static_cast<std::int32_t>(h), 1};
  blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  blit.dstOffsets[1] = {static_cast<std::int32_t>(e.width), static_cast<std::int32_t>(e.height), 1};
  vkCmdBlitImage(mCmd, picture, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, target, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                 1, &blit, VK_FILTER_LINEAR);
  // The panels over the picture; the render pass leaves the image ready to present.
  VkRenderPassBeginInfo pass{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  pass.renderPass = mRenderPass;
  pass.framebuffer = mFramebuffers[index];
  pass.renderArea = {{0, 0}, e};
  vkCmdBeginRenderPass(mCmd, &pass, VK_SUBPASS_CONTENTS_INLINE);
  if (overlay) overlay(mCmd);
  vkCmdEndRenderPass(mCmd);
  // Back to where the renderer and readPixels() expect it.
  transitionImage(mCmd, picture, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                          VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_BLIT_BIT,
                          VK_ACCESS_2_TRANSFER_READ_BIT, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                          VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
  HS_VK(vkEndCommandBuffer(mCmd));

  VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  wait.semaphore = mReady;
  wait.stageMask = VK_PIPELINE_STAGE_2_BLIT_BIT;
  VkSemaphoreSubmitInfo signal{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  signal.semaphore = mDone;
  signal.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
  VkCommandBufferSubmitInfo cmdInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  cmdInfo.commandBuffer = mCmd;
  VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  submit.waitSemaphoreInfoCount = 1;
  submit.pWaitSemaphoreInfos = &wait;
  submit.commandBufferInfoCount = 1;
  submit.pCommandBufferInfos = &cmdInfo;
  submit.signalSemaphoreInfoCount = 1;
  submit.pSignalSemaphoreInfos = &signal;
  HS_VK(vkQueueSubmit2(mContext.queue(), 1, &submit, VK_NULL_HANDLE));
  const bool ok = mSwapchain->present(index, mDone);
  // One frame in flight: the renderer writes its uniforms from the host when it records.
  HS_VK(vkQueueWaitIdle(mContext.queue()));
  return {true, !ok};
}

void Presenter::createRenderPass() {
  VkAttachmentDescription color{};
  color.format = mSwapchain->format();
  color.samples = VK_SAMPLE_COUNT_1_BIT;
  color.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD; // the blitted picture
  color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  color.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  color.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  color.initialLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
  color.finalLayout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR;
  VkAttachmentReference ref{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  VkSubpassDescription subpass{};
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  subpass.colorAttachmentCount = 1;
  subpass.pColorAttachments = &ref;
  VkSubpassDependency after{};
  after.srcSubpass = VK_SUBPASS_EXTERNAL;
  after.dstSubpass = 0;
  after.srcStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT;
  after.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  after.dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  after.dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  VkRenderPassCreateInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  info.attachmentCount = 1;
  info.pAttachments = &color;
  info.subpassCount = 1;
  info.pSubpasses = &subpass;
  info.dependencyCount = 1;
  info.pDependencies = &after;
  HS_VK(vkCreateRenderPass(mContext.device(), &info, nullptr, &mRenderPass));
}

void Presenter::createFramebuffers() {
  const VkExtent2D e = mSwapchain->extent();
  for (std::uint32_t i = 0; i < mSwapchain->imageCount(); ++i) {
    const VkImageView view = mSwapchain->view(i);
    VkFramebufferCreateInfo info{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
    info.renderPass = mRenderPass;
    info.attachmentCount = 1;
    info.pAttachments = &view;
    info.width = e.width;
    info.height = e.height;
    info.layers = 1;
    VkFramebuffer fb = VK_NULL_HANDLE;
    HS_VK(vkCreateFramebuffer(mContext.device(), &info, nullptr, &fb));
    mFramebuffers.push_back(fb);
  }
}

void Presenter::destroyFramebuffers() {
  for (VkFramebuffer fb : mFramebuffers) vkDestroyFramebuffer(mContext.device(), fb, nullptr);
  mFramebuffers.clear();
}

} // namespace hs::engine
