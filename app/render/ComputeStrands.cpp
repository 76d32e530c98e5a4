#include "ComputeStrands.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "Barriers.h"
#include "Context.h"
#include "hair_shared.h"
#include "spirv/strand_raster_comp.h"
#include "spirv/strand_resolve_frag.h"
#include "spirv/strand_resolve_vert.h"

namespace hs::app {

namespace {

constexpr VkDescriptorType kStorage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
constexpr VkDescriptorType kUniform = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
// The rasterizer reads its inputs as texels: lavapipe fetches those for 8 invocations at once,
// where a storage buffer read at a per-invocation index is a loop over them.
constexpr VkDescriptorType kTexels = VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER;
const engine::BufferBinding kRasterBindings[] = {
    {gpu::kBindingRenderCamera, kUniform},
    {gpu::kBindingRenderShading, kUniform},
    {gpu::kBindingRenderPointsIn, kTexels, VK_FORMAT_R32G32B32A32_SFLOAT},
    {gpu::kBindingRenderLineAttributes, kTexels, VK_FORMAT_R32G32B32A32_UINT},
    {gpu::kBindingRasterHeadDepth, kTexels, VK_FORMAT_R32_SFLOAT},
    {gpu::kBindingRasterPixels, kStorage}};
const engine::BufferBinding kResolveBindings[] = {{gpu::kBindingRenderCamera, kUniform},
                                                  {gpu::kBindingRasterPixels, kStorage}};

constexpr std::uint32_t kGroup = 64; // strand_raster.comp's local_size_x

// How far behind the nearest hair in a pixel the strands' weight falls to 1/e (scene units: 4 mm,
// a few layers of hair).
constexpr float kRasterDepthFalloff = 0.004f;

// The per-pixel sums' bytes, which are one binding.
VkDeviceSize pixelBytes(const engine::Context& context, std::uint32_t width, std::uint32_t height) {
  const std::uint64_t pixels = std::uint64_t{width} * height;
  const std::uint64_t bytes = pixels * gpu::kRasterPixelWords * sizeof(std::uint32_t);
  const std::uint64_t limit = context.limits().maxStorageBufferRange;
  if (bytes > limit) {
    const std::uint64_t most = limit / (gpu::kRasterPixelWords * sizeof(std::uint32_t));
    const auto side = static_cast<std::uint64_t>(std::sqrt(static_cast<double>(most) * width / height));
    throw std::invalid_argument("a " + std::to_string(width) + "x" + std::to_string(height) +
                                " picture of compute strands needs " + std::to_string(bytes >> 20) +
                                " MiB of per-pixel sums in one storage binding, over this device's maxStorageBufferRange of " +
                                std::to_string(limit >> 20) + " MiB (" + context.deviceName() + "): at most " +
                                std::to_string(most) + " pixels (" + std::to_string(side) + "x" +
                                std::to_string(side * height / width) +
                                " at this aspect); choose a smaller --size or --strand-primitive line or ribbon");
  }
  return bytes;
}

engine::GraphicsPipelineDesc resolveDesc() {
  engine::GraphicsPipelineDesc desc = engine::OffscreenTarget::pipelineDesc(
      strand_resolve_vert_spv, strand_resolve_frag_spv, kResolveBindings, VK_SAMPLE_COUNT_1_BIT);
  desc.blend = true;
  desc.depthWrite = false; // at depth 0, over everything: the rasterizer has done the depth test
  return desc;
}

} // namespace

ComputeStrands::ComputeStrands(const engine::Context& context, const engine::Buffer& camera,
                               const engine::Buffer& shading, std::uint32_t width, std::uint32_t height)
    : mContext(context), mCamera(camera), mShading(shading),
      mHeadDepth(context, std::uint64_t{width} * height * sizeof(float),
                 VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                 engine::MemoryIntent::Device, "head depth"),
      mPixels(context, pixelBytes(context, width, height),
              VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT, engine::MemoryIntent::Device,
              "compute strand pixels"),
      mResolve(context, resolveDesc()),
      mResolveSet(context, mResolve.setLayout(),
                  std::initializer_list<engine::BoundBuffer>{{kResolveBindings[0], &camera},
                                                             {kResolveBindings[1], &mPixels}}) {
  for (std::uint32_t phase : {0u, 1u})
    mRaster[phase].emplace(context, strand_raster_comp_spv, kRasterBindings,
                           static_cast<std::uint32_t>(sizeof(gpu::StrandRasterPush)),
                           std::span<const std::uint32_t>(&phase, 1));
}

engine::DescriptorSet ComputeStrands::batchSet(const engine::Buffer& renderPoints,
                                               const engine::Buffer& lineAttributes) const {
  return engine::DescriptorSet(mContext, mRaster[0]->setLayout(), // the same layout in both
                               std::initializer_list<engine::BoundBuffer>{{kRasterBindings[0], &mCamera},
                                                                          {kRasterBindings[1], &mShading},
                                                                          {kRasterBindings[2], &renderPoints},
                                                                          {kRasterBindings[3], &lineAttributes},
                                                                          {kRasterBindings[4], &mHeadDepth},
                                                                          {kRasterBindings[5], &mPixels}});
}

void ComputeStrands::record(VkCommandBuffer cmd, const engine::OffscreenTarget& target, float level,
                            std::span<const Batch> batches) const {
  target.endRendering(cmd);
  // The last frame's reads of the head depth and the sums before this frame's writes.
  engine::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, 0,
                        VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, 0);
  target.copyDepthTo(cmd, mHeadDepth.handle());
  vkCmdFillBuffer(cmd, mPixels.handle(), 0, VK_WHOLE_SIZE, 0);
  engine::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                        VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                        VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT |
                            VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
  const std::uint32_t maxGroups = mContext.limits().maxComputeWorkGroupCount[0];
  for (std::uint32_t phase : {0u, 1u}) {
    const engine::ComputePipeline& pipeline = *mRaster[phase];
    if (phase == 1) engine::computeToCompute(cmd); // every nearest depth before any weight
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.pipeline());
    for (const Batch& batch : batches) {
      const VkDescriptorSet set = batch.set->handle();
      vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.layout(), 0, 1, &set, 0, nullptr);
      // A batch past the workgroup count limit takes several dispatches.
      for (std::uint32_t first = 0; first < batch.renderPointCount;) {
        const std::uint32_t groups = std::min(engine::divideRoundUp(batch.renderPointCount - first, kGroup), maxGroups);
        const gpu::StrandRasterPush push{batch.renderPointCount, level, batch.widthScale, kRasterDepthFalloff,
                                         first, batch.minPixels, 0, 0};
        vkCmdPushConstants(cmd, pipeline.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
        vkCmdDispatch(cmd, groups, 1, 1);
        first += std::min(groups * kGroup, batch.renderPointCount - first);
      }
    }
  }
  engine::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                        VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
  target.continueRendering(cmd);
  const VkDescriptorSet set = mResolveSet.handle();
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, mResolve.pipeline());
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, mResolve.layout(), 0, 1, &set, 0, nullptr);
  vkCmdDraw(cmd, 3, 1, 0, 0);
}

} // namespace hs::app
