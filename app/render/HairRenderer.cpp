#include "HairRenderer.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>

#include "Barriers.h"
#include "Context.h"
#include "HairBuffers.h"
#include "HairLayout.h"
#include "LineDetail.h"
#include "Mesh.h"
#include "Occluder.h"
#include "Scene.h"
#include "StrandLevels.h"
#include "hair_shared.h"
#include "spirv/hair_frag.h"
#include "spirv/hair_line_frag.h"
#include "spirv/hair_line_vert.h"
#include "spirv/hair_vert.h"
#include "spirv/head_frag.h"
#include "spirv/head_vert.h"

namespace hs::app {

std::string_view primitiveName(StrandPrimitive primitive) {
  switch (primitive) {
  case StrandPrimitive::Ribbon: return "ribbon";
  case StrandPrimitive::Line: return "line";
  case StrandPrimitive::Compute: return "compute";
  }
  return "?";
}

std::optional<StrandPrimitive> parseStrandPrimitive(std::string_view name) {
  for (StrandPrimitive p : kStrandPrimitives)
    if (primitiveName(p) == name) return p;
  return std::nullopt;
}

namespace {
bool cpuDevice(const engine::Context& context) {
  return context.properties().deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU;
}
} // namespace

StrandPrimitive defaultStrandPrimitive(const engine::Context& context) {
  // On lavapipe lines drew a render point in 0.37-0.39x the ribbons' time, the fastest of the
  // three, with the picture closest to the ribbons' in colour (docs/performance.md, "Strand
  // primitives"). A GPU draws ribbons at full quality.
  return cpuDevice(context) ? StrandPrimitive::Line : StrandPrimitive::Ribbon;
}

std::string pictureDescription(const HairRenderer& renderer) {
  const auto samples = static_cast<unsigned>(renderer.samples());
  return std::string(primitiveName(renderer.primitive())) + " strands, " + std::to_string(samples) + " sample" +
         (samples > 1 ? "s" : "") + " per pixel";
}

VkSampleCountFlagBits defaultSamples(const engine::Context& context) {
  return cpuDevice(context) ? VK_SAMPLE_COUNT_1_BIT : VK_SAMPLE_COUNT_8_BIT;
}

RenderStyle styleOf(const compute::Scene& scene) {
  RenderStyle style;
  style.rootColor = scene.render.rootColor;
  style.tipColor = scene.render.tipColor;
  style.skinColor = scene.render.skinColor;
  style.background = scene.render.background;
  return style;
}

namespace {

constexpr VkDescriptorType kStorage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
constexpr VkDescriptorType kUniform = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;

const engine::BufferBinding kHeadBindings[] = {{gpu::kBindingRenderCamera, kUniform},
                                               {gpu::kBindingRenderShading, kUniform},
                                               {gpu::kBindingHeadPositions, kStorage},
                                               {gpu::kBindingHeadNormals, kStorage}};
const engine::BufferBinding kHairBindings[] = {{gpu::kBindingRenderCamera, kUniform},
                                               {gpu::kBindingRenderShading, kUniform},
                                               {gpu::kBindingRenderPointsIn, kStorage},
                                               {gpu::kBindingRenderStrands, kStorage},
                                               {gpu::kBindingRenderStrandOrder, kStorage}};
const engine::BufferBinding kLineBindings[] = {{gpu::kBindingRenderCamera, kUniform},
                                               {gpu::kBindingRenderShading, kUniform}};

std::vector<glm::vec4> toVec4(const std::vector<glm::vec3>& v, float w) {
  std::vector<glm::vec4> out;
  out.reserve(v.size());
  for (const glm::vec3& p : v) out.emplace_back(p, w);
  return out;
}

engine::GraphicsPipelineDesc headDesc(VkSampleCountFlagBits samples) {
  auto desc = engine::OffscreenTarget::pipelineDesc(head_vert_spv, head_frag_spv, kHeadBindings, samples);
  // Heads are wound counter-clockwise seen from outside (Head.h), and so they are in the
  // framebuffer: Camera::projection()'s y flip undoes Vulkan's downward framebuffer y.
  desc.cullMode = VK_CULL_MODE_BACK_BIT;
  return desc;
}

// The ribbon or the line pipeline.
engine::GraphicsPipelineDesc hairDesc(const engine::Context& context, VkSampleCountFlagBits samples,
                                      StrandPrimitive primitive) {
  engine::GraphicsPipelineDesc desc;
  if (primitive == StrandPrimitive::Line) {
    desc.dynamicLineWidth = context.wideLines();
    const bool wide = desc.dynamicLineWidth;
    desc = engine::OffscreenTarget::pipelineDesc(hair_line_vert_spv, hair_line_frag_spv, kLineBindings, samples);
    desc.dynamicLineWidth = wide;
    desc.topology = VK_PRIMITIVE_TOPOLOGY_LINE_STRIP;
    desc.primitiveRestart = true;
    desc.vertexBindings = lineVertexBindings();
    desc.vertexAttributes = lineVertexAttributes();
  } else {
    desc = engine::OffscreenTarget::pipelineDesc(hair_vert_spv, hair_frag_spv, kHairBindings, samples);
    desc.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_STRIP;
  }
  desc.pushConstantBytes = sizeof(gpu::HairDrawPush);
  desc.blend = true;
  return desc;
}

} // namespace

HairRenderer::HairRenderer(const engine::Context& context, const compute::Mesh& headMesh,
                           std::span<const HairSource> hair, std::uint32_t width, std::uint32_t height,
                           VkSampleCountFlagBits samples, bool keepBackground, StrandPrimitive primitive)
    : HairRenderer(context, DrawnHead{headMesh.simplified(kMaxHeadTriangles)}, hair, width, height, samples,
                   keepBackground, primitive) {}

HairRenderer::HairRenderer(const engine::Context& context, const DrawnHead& drawn, std::span<const HairSource> hair,
                           std::uint32_t width, std::uint32_t height, VkSampleCountFlagBits samples,
                           bool keepBackground, StrandPrimitive primitive)
    : mContext(context), mPrimitive(primitive),
      mTarget(context, width, height, primitive == StrandPrimitive::Compute ? VK_SAMPLE_COUNT_1_BIT : samples,
              keepBackground),
      mHeadIndexCount(static_cast<std::uint32_t>(drawn.mesh.indices.size())),
      mCamera(context, sizeof(gpu::CameraGpu), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, engine::MemoryIntent::Upload,
              "camera"),
      mShading(context, sizeof(gpu::HairShadingGpu), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
               engine::MemoryIntent::Upload, "shading"),
      mHeadPositions(engine::createDeviceBuffer(context, std::span<const glm::vec4>(toVec4(drawn.mesh.positions, 1.0f)),
                                                VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "head positions")),
      mHeadNormals(engine::createDeviceBuffer(context, std::span<const glm::vec4>(toVec4(drawn.mesh.normals, 0.0f)),
                                              VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "head normals")),
      mHeadIndices(engine::createDeviceBuffer(context, std::span<const std::uint32_t>(drawn.mesh.indices),
                                              VK_BUFFER_USAGE_INDEX_BUFFER_BIT, "head indices")),
      mHeadPipeline(context, headDesc(mTarget.samples())),
      mHeadSet(context, mHeadPipeline.setLayout(),
               std::initializer_list<engine::BoundBuffer>{{kHeadBindings[0], &mCamera},
                                                          {kHeadBindings[1], &mShading},
                                                          {kHeadBindings[2], &mHeadPositions},
                                                          {kHeadBindings[3], &mHeadNormals}}),
      mLineTolerance(kLineTolerancePixels), mKeepBackground(keepBackground),
      mWidths(primitive == StrandPrimitive::Line && context.wideLines()
                  ? std::min(StrandWidths::kMaxPixels, context.limits().lineWidthRange[1])
                  : StrandWidths::kMaxPixels,
              context.wideLines()) {
  if (drawn.mesh.normals.size() != drawn.mesh.positions.size())
    throw std::invalid_argument("head mesh has no normals");
  if (primitive == StrandPrimitive::Ribbon)
    mRibbonPipeline.emplace(context, hairDesc(context, mTarget.samples(), StrandPrimitive::Ribbon));
  else
    mLinePipeline.emplace(context, hairDesc(context, mTarget.samples(), StrandPrimitive::Line));
  if (primitive == StrandPrimitive::Line) {
    mLineIndexPipeline.emplace(lineStripPipeline(context));
    mDrawnHead = drawn.mesh;
    mHeadBounds = drawn.mesh.bounds();
  }
  if (primitive == StrandPrimitive::Compute) mComputeStrands.emplace(context, mCamera, mShading, width, height);
  mHair.reserve(hair.size());
  for (const HairSource& source : hair) mHair.push_back(hairSet(source, primitive));
}

HairRenderer::HairSet HairRenderer::hairSet(const HairSource& source, StrandPrimitive drawnAs) const {
  const compute::HairLayout& layout = *source.layout;
  HairSet hair{drawnAs, source.firstStrand, layout.renderPointCount, &source.buffers->renderPoints,
               &source.buffers->levels};
  if (layout.wispCount() > 0)
    hair.strandsPerWisp = static_cast<std::uint32_t>(
        std::lround(static_cast<double>(layout.strandCount()) / static_cast<double>(layout.wispCount())));
  if (drawnAs == StrandPrimitive::Ribbon) {
    // Each wisp's strands in its level-of-detail order, where its instances look them up.
    std::vector<std::uint32_t> order(layout.strands.size());
    for (const gpu::WispGpu& w : layout.wisps)
      for (std::uint32_t s = w.firstStrand; s < w.firstStrand + w.strandCount; ++s)
        order[w.firstStrand + hair.levels->rank[s]] = s;
    hair.strandOrder.emplace(engine::createStorageBuffer(mContext, order, "strand order"));
    hair.set.emplace(mContext, mRibbonPipeline->setLayout(),
                     std::initializer_list<engine::BoundBuffer>{{kHairBindings[0], &mCamera},
                                                                {kHairBindings[1], &mShading},
                                                                {kHairBindings[2], &source.buffers->renderPoints},
                                                                {kHairBindings[3], &source.buffers->strands},
                                                                {kHairBindings[4], &*hair.strandOrder}});
    hair.draws.reserve(layout.wisps.size());
    for (const gpu::WispGpu& w : layout.wisps) {
      const std::uint32_t renderPoints = layout.strands[w.firstStrand].renderPointCount;
      hair.draws.push_back({2 * renderPoints, w.strandCount, w.firstStrand});
    }
    return hair;
  }
  hair.lineAttributes.emplace(engine::createDeviceBuffer(
      mContext, std::span<const gpu::LineAttributesGpu>(lineAttributes(layout, source.firstStrand, *hair.levels)),
      VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT, "hair line attributes"));
  if (drawnAs == StrandPrimitive::Compute) {
    hair.set.emplace(mComputeStrands->batchSet(source.buffers->renderPoints, *hair.lineAttributes));
    return hair;
  }
  hair.set.emplace(mContext, mLinePipeline->setLayout(),
                   std::initializer_list<engine::BoundBuffer>{{kLineBindings[0], &mCamera},
                                                              {kLineBindings[1], &mShading}});
  hair.lineStrips.emplace(mContext, layout, *hair.levels, *source.buffers, mCamera,
                          mLineIndexPipeline ? &*mLineIndexPipeline : nullptr);
  return hair;
}

void HairRenderer::setLiveHair(const compute::HairBuffers* hair, const compute::HairLayout* layout) {
  mLive.reset();
  // The live wisp is one wisp drawn in the scope's own pass: lines where the hairstyle is splatted.
  const StrandPrimitive drawnAs = mPrimitive == StrandPrimitive::Compute ? StrandPrimitive::Line : mPrimitive;
  if (hair && layout) mLive.emplace(hairSet({layout, hair}, drawnAs));
}

void HairRenderer::record(VkCommandBuffer cmd, const compute::Camera& camera, const RenderStyle& style,
                          const std::function<void(VkCommandBuffer)>& overlay,
                          const std::function<void(VkCommandBuffer)>& stripsDone) {
  // Below full density, when asked, the picture is drawn at half the size and scaled up.
  const bool reduced = mReduced && mLevel < 1.0f && !mKeepBackground && mPrimitive != StrandPrimitive::Compute &&
                       mWidths.reducedAt(mLevel);
  const engine::OffscreenTarget& target = reduced ? *mReduced : mTarget;
  writeUniforms(camera, style, target);
  recordLineIndices(cmd, true, stripsDone);
  const float clear[4] = {style.background.r, style.background.g, style.background.b, 1.0f};
  target.beginRendering(cmd, clear);
  recordHead(cmd);

  if (mPrimitive == StrandPrimitive::Compute)
    recordComputeStrands(cmd);
  else
    for (const HairSet& hair : mHair) recordHair(cmd, hair, mLevel);
  if (mTarget.keepable() && mKeepBackground) {
    // The background without the live hair; the live hair drawn over it as recordLiveOver() will.
    if (overlay) overlay(cmd);
    mTarget.endRendering(cmd);
    mTarget.keepBackground(cmd);
    mShownReduced = false;
    if (mLive) recordLiveOver(cmd);
    return;
  }
  if (mLive) recordHair(cmd, *mLive, 1.0f);
  if (overlay) overlay(cmd);
  target.endRendering(cmd);
  mShownReduced = reduced; // shown as it is (a window scales it up as it copies it), read scaled up
  if (mTarget.keepable()) mTarget.forgetBackground();
}

std::size_t HairRenderer::wispCount() const {
  std::size_t wisps = 0;
  for (const HairSet& hair : mHair) wisps += hair.draws.size();
  return wisps;
}

std::uint64_t HairRenderer::wispRenderPoints(std::size_t wisp) const {
  std::size_t inBatch = wisp;
  for (const HairSet& hair : mHair) {
    if (inBatch < hair.draws.size())
      return std::uint64_t{hair.draws[inBatch].vertexCount / 2} * hair.draws[inBatch].strandCount;
    inBatch -= hair.draws.size();
  }
  throw std::out_of_range("HairRenderer::wispRenderPoints: no wisp " + std::to_string(wisp));
}

void HairRenderer::recordWisps(VkCommandBuffer cmd, const compute::Camera& camera, const RenderStyle& style,
                               std::size_t first, std::size_t end) {
  if (mPrimitive != StrandPrimitive::Ribbon || mLevel < 1.0f || mLive || mKeepBackground)
    throw std::logic_error("HairRenderer::recordWisps: ribbons at full density, no live hair, no background kept");
  end = std::min(end, wispCount());
  writeUniforms(camera, style, mTarget);
  if (first == 0) {
    const float clear[4] = {style.background.r, style.background.g, style.background.b, 1.0f};
    mTarget.beginRendering(cmd, clear);
    recordHead(cmd);
  } else {
    mTarget.continueRendering(cmd);
  }
  std::size_t base = 0; // the first wisp of this batch, over every batch
  for (const HairSet& hair : mHair) {
    const std::size_t from = std::clamp(first, base, base + hair.draws.size()) - base;
    const std::size_t to = std::clamp(end, base, base + hair.draws.size()) - base;
    if (from < to) recordHair(cmd, hair, 1.0f, from, to);
    base += hair.draws.size();
  }
  mTarget.endRendering(cmd);
  mShownReduced = false;
}

void HairRenderer::writeUniforms(const compute::Camera& camera, const RenderStyle& style,
                                 const engine::OffscreenTarget& target) {
  compute::Camera view = camera;
  view.width = static_cast<int>(target.width());
  view.height = static_cast<int>(target.height());
  const glm::mat4 projection = view.projection();
  gpu::CameraGpu cam{};
  cam.viewProjection = projection * view.view();
  cam.eye = glm::vec4(view.eye, 1.0f);
  cam.lightDir = glm::vec4(glm::normalize(style.lightDirection), 0.0f);
  cam.viewport = glm::vec2(static_cast<float>(view.width), static_cast<float>(view.height));
  cam.focalPixels = std::abs(projection[1][1]) * 0.5f * static_cast<float>(view.height);
  mCamera.write(&cam, sizeof(cam));
  mEye = view.eye;
  mFocalPixels = cam.focalPixels;
  mPixelsPerUnit = cam.focalPixels / std::max(glm::distance(view.eye, view.target), 1e-6f);
  mPicturePixelsPerUnit = mPixelsPerUnit * static_cast<float>(mTarget.height()) / static_cast<float>(target.height());

  gpu::HairShadingGpu shading{};
  shading.rootColor = glm::vec4(style.rootColor, 1.0f);
  shading.tipColor = glm::vec4(style.tipColor, 1.0f);
  shading.skinColor = glm::vec4(style.skinColor, 1.0f);
  shading.specularPower = 80.0f;
  shading.specularStrength = 0.6f;
  shading.secondaryShift = 0.12f;
  shading.opacity = style.opacity;
  mShading.write(&shading, sizeof(shading));
}

void HairRenderer::recordHead(VkCommandBuffer cmd) const {
  VkDescriptorSet set = mHeadSet.handle();
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, mHeadPipeline.pipeline());
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, mHeadPipeline.layout(), 0, 1, &set, 0, nullptr);
  vkCmdBindIndexBuffer(cmd, mHeadIndices.handle(), 0, VK_INDEX_TYPE_UINT32);
  vkCmdDrawIndexed(cmd, mHeadIndexCount, 1, 0, 0, 0);
}

engine::Presenter::Picture HairRenderer::shownPicture() const {
  const engine::OffscreenTarget& shown = mShownReduced ? *mReduced : mTarget;
  return {shown.pictureImage(), shown.width(), shown.height()};
}

std::vector<std::uint8_t> HairRenderer::readPixels() const {
  if (mShownReduced) mContext.submitAndWait([&](VkCommandBuffer cmd) { mTarget.blitPictureFrom(cmd, *mReduced); });
  return mTarget.readPixels();
}

void HairRenderer::setReducedBelowFull(bool reduced) {
  if (!reduced) {
    mReduced.reset();
    return;
  }
  if (!mReduced)
    mReduced.emplace(mContext, (mTarget.width() + 1) / 2, (mTarget.height() + 1) / 2, mTarget.samples(), false);
}

void HairRenderer::setKeepBackground(bool keep) {
  if (keep && !mTarget.keepable())
    throw std::logic_error("HairRenderer::setKeepBackground: the renderer was not made to keep a background");
  mKeepBackground = keep;
}

void HairRenderer::recordHair(VkCommandBuffer cmd, const HairSet& hair, float level, std::size_t firstWisp,
                              std::size_t endWisp) const {
  const engine::GraphicsPipeline& pipeline =
      hair.drawnAs == StrandPrimitive::Ribbon ? *mRibbonPipeline : *mLinePipeline;
  const VkDescriptorSet set = hair.set->handle();
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline.pipeline());
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline.layout(), 0, 1, &set, 0, nullptr);
  const float scale = StrandWidths::scale(*hair.levels, level);
  // Fewer strands stand for the whole hairstyle by being drawn wider (lines only where the device
  // draws wide lines; one with wideLines draws at least 8 - granularity pixels wide).
  float minPixels = compensationPixels(hair, level);
  if (hair.drawnAs == StrandPrimitive::Line) {
    if (mContext.wideLines())
      vkCmdSetLineWidth(cmd, linePixels(hair, level));
    else
      minPixels = 1.0f;
  }
  const gpu::HairDrawPush push{hair.firstStrand, scale, level < 1.0f ? 1u : 0u, minPixels};
  vkCmdPushConstants(cmd, pipeline.layout(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                     sizeof(push), &push);
  if (hair.drawnAs == StrandPrimitive::Line) {
    if (hair.levels->drawnAt(level) == 0) return; // a hairstyle of no strands binds no render points
    const VkBuffer buffers[] = {hair.renderPoints->handle(), hair.renderPoints->handle(), hair.lineAttributes->handle()};
    const VkDeviceSize offsets[] = {0, sizeof(glm::vec4), 0};
    vkCmdBindVertexBuffers(cmd, 0, 3, buffers, offsets);
    hair.lineStrips->recordDraw(cmd, level);
    return;
  }
  for (std::size_t w = firstWisp; w < std::min(endWisp, hair.draws.size()); ++w) {
    const WispDraw& draw = hair.draws[w];
    vkCmdDraw(cmd, draw.vertexCount, compute::drawnInWisp(draw.strandCount, level), 0, draw.firstStrand);
  }
}

void HairRenderer::recordLineIndices(VkCommandBuffer cmd, bool hairstyle,
                                     const std::function<void(VkCommandBuffer)>& stripsDone) const {
  if (!mLineIndexPipeline) return;
  // The last picture's index reads before this one's writes, and its strips' ends (LineStrips)
  // before this one reads them; this one's writes before its draws.
  engine::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_INDEX_INPUT_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                        VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                        VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, mLineIndexPipeline->pipeline());
  // The strips the draw reads, at the hairstyle's level (the live hair is drawn whole).
  if (hairstyle)
    for (const HairSet& hair : mHair)
      hair.lineStrips->recordRewrite(cmd, *mLineIndexPipeline, mLevel, mLineTolerance,
                                     occluderFor(linePixels(hair, mLevel)));
  if (mLive)
    mLive->lineStrips->recordRewrite(cmd, *mLineIndexPipeline, 1.0f, mLineTolerance,
                                     occluderFor(linePixels(*mLive, 1.0f)));
  engine::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                        VK_PIPELINE_STAGE_2_INDEX_INPUT_BIT, VK_ACCESS_2_INDEX_READ_BIT);
  if (stripsDone) stripsDone(cmd);
}

std::vector<std::uint32_t> HairRenderer::readLineStrips(std::size_t batch) const {
  if (batch >= mHair.size() || !mHair[batch].lineStrips)
    throw std::out_of_range("HairRenderer::readLineStrips: no line batch " + std::to_string(batch));
  return mHair[batch].lineStrips->read();
}

void HairRenderer::setLineTolerance(float pixels) {
  if (!(pixels >= 0.0f && pixels <= 16.0f))
    throw std::invalid_argument("line tolerance: expected 0 to 16 pixels, got " + std::to_string(pixels));
  mLineTolerance = pixels;
}

float HairRenderer::linePixels(const HairSet& hair, float level) const {
  return mWidths.linePixels(*hair.levels, hair.strandsPerWisp, level, mPixelsPerUnit);
}

const std::optional<compute::Ellipsoid>& HairRenderer::headOccluder() const {
  if (mDrawnHead) {
    mHeadOccluder = compute::inscribedEllipsoid(*mDrawnHead);
    mDrawnHead.reset();
  }
  return mHeadOccluder;
}

void HairRenderer::shareHeadOccluder(const HairRenderer& drawingTheSameHead) {
  // Both draw strips: a renderer without them has no occluder to give, nor a use for one.
  if (!mLineIndexPipeline || !drawingTheSameHead.mLineIndexPipeline) return;
  mHeadOccluder = drawingTheSameHead.headOccluder();
  mDrawnHead.reset();
}

LineOccluder HairRenderer::occluderFor(float pixels) const {
  return mLineOcclusion ? app::lineOccluder(headOccluder(), mHeadBounds, mEye, mFocalPixels, pixels) : LineOccluder{};
}

LineOccluder HairRenderer::lineOccluder(std::size_t batch) const {
  if (batch >= mHair.size() || !mHair[batch].lineStrips)
    throw std::out_of_range("HairRenderer::lineOccluder: no line batch " + std::to_string(batch));
  return occluderFor(linePixels(mHair[batch], mLevel));
}

float HairRenderer::compensationPixels(const HairSet& hair, float level) const {
  return mWidths.pixels(*hair.levels, hair.strandsPerWisp, level, mPixelsPerUnit);
}

void HairRenderer::setLevel(float level) {
  if (!(level > 0.0f)) throw std::invalid_argument("HairRenderer::setLevel: a level must be above 0");
  mLevel = std::min(level, 1.0f);
}

std::uint64_t HairRenderer::lineSegments() const {
  std::uint64_t segments = 0;
  for (const HairSet& hair : mHair)
    if (hair.drawnAs == StrandPrimitive::Line && hair.lineStrips) segments += hair.lineStrips->segments(mLevel);
  return segments;
}

std::uint64_t HairRenderer::drawnStrands() const {
  std::uint64_t drawn = 0;
  for (const HairSet& hair : mHair) drawn += hair.levels->drawnAt(mLevel);
  return drawn;
}

std::uint64_t HairRenderer::strandCount() const {
  std::uint64_t strands = 0;
  for (const HairSet& hair : mHair) strands += hair.levels->order.size();
  return strands;
}

void HairRenderer::recordComputeStrands(VkCommandBuffer cmd) {
  std::vector<ComputeStrands::Batch> batches;
  batches.reserve(mHair.size());
  for (const HairSet& hair : mHair)
    batches.push_back({&*hair.set, hair.renderPointCount, StrandWidths::scale(*hair.levels, mLevel),
                       compensationPixels(hair, mLevel)});
  mComputeStrands->record(cmd, mTarget, mLevel, batches);
}

void HairRenderer::recordLiveOver(VkCommandBuffer cmd, const std::function<void(VkCommandBuffer)>& stripsDone) {
  if (!mTarget.hasBackground()) throw std::logic_error("HairRenderer::recordLiveOver: no background was kept");
  recordLineIndices(cmd, false, stripsDone);
  mTarget.beginRenderingOver(cmd);
  if (mLive) recordHair(cmd, *mLive, 1.0f);
  mTarget.endRendering(cmd);
  mShownReduced = false;
}

} // namespace hs::app
