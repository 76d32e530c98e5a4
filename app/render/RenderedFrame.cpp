#include "RenderedFrame.h"

#include <algorithm>
#include <stdexcept>

#include "Barriers.h"
#include "Buffer.h"
#include "Context.h"
#include "ForceFieldPass.h"
#include "Simulation.h"
#include "WispFormation.h"

namespace hs::app {

namespace {

compute::Frame::Motion motionOf(const compute::PreparedScene& prepared, bool animate) {
  if (!animate) return compute::Frame::Motion::Rest;
  return prepared.keyFrames ? compute::Frame::Motion::KeyFrames : compute::Frame::Motion::Physics;
}

} // namespace

// Rendered strands rest on the skin, not in it: half a percent of the skull radius (0.44 mm on the
// built-in head), thinner than the physical masses' margin, which keeps whole segments clear.
float RenderedFrame::renderCollisionMargin(const compute::PreparedScene& prepared) {
  return 0.005f * prepared.head->skull().radius;
}

RenderedFrame::RenderedFrame(const engine::Context& context, compute::PreparedScene& prepared,
                           const compute::Scene& scene, std::optional<PictureOptions> picture, bool animate,
                           std::uint64_t maxBindingBytes)
    : mContext(context), mHeadDistance(context, *prepared.distance),
      mFrame(context, prepared, scene, motionOf(prepared, animate), mHeadDistance, renderCollisionMargin(prepared),
             maxBindingBytes),
      // The hair's passes, the extra passes' one mark, the line strips, the render.
      mTimer(context, mFrame.timerSlots(3)) {
  const bool showField = picture && picture->showField;
  if (showField && mFrame.motion() != compute::Frame::Motion::Physics)
    throw std::invalid_argument("showing the force field needs an animated, rendered physics scene");
  if (picture)
    mRenderer.emplace(context, prepared.head->mesh(), hairSources(), picture->size.x, picture->size.y,
                      picture->samples.value_or(defaultSamples(context)), picture->keepBackground,
                      picture->primitive.value_or(defaultStrandPrimitive(context)));
  if (picture && picture->lineTolerance) mRenderer->setLineTolerance(*picture->lineTolerance);
  if (picture) mRenderer->setLineOcclusion(picture->lineOcclusion);
  if (picture && picture->reducedBelowFull) mRenderer->setReducedBelowFull(true);
  if (picture && picture->lodStrands) setLevel(compute::levelFraction(*picture->lodStrands, mRenderer->strandCount()));
  if (showField) // every batch splats the same strokes into the same grid: the first one's field
    mFieldArrows.emplace(context, *mRenderer, mFrame.batches().front().simulation->field().buffers(),
                         FieldArrowRenderer::maxStrength(prepared.forceSegments));
}

engine::GpuTimer* RenderedFrame::passTimer() { return mPassTimes ? &mTimer : nullptr; }

std::function<void(VkCommandBuffer)> RenderedFrame::stripsDone() {
  if (!mPassTimes) return {};
  return [this](VkCommandBuffer c) { mTimer.mark(c, std::string(compute::passName(compute::Pass::LineStrips))); };
}

void RenderedFrame::endTiming(VkCommandBuffer cmd) {
  if (mPassTimes && mRenderer) mTimer.mark(cmd, std::string(compute::passName(compute::Pass::Render)));
  if (!mPassTimes) mTimer.mark(cmd, kFrameTime);
}

void RenderedFrame::record(VkCommandBuffer cmd, std::optional<std::uint64_t> frame, const ExtraPasses& extra,
                          const compute::Camera& camera, const RenderStyle& style) {
  mTimer.begin(cmd);
  if (frame && !(mFormedFrame && mFrame.holds(*frame, *mFormedFrame))) {
    mFrame.record(cmd, passTimer(), *frame);
    mFormedFrame = frame;
  }
  if (frame && mFieldArrows)
    mFieldActs = mFrame.batches().front().simulation->field().acts(mFrame.secondsAt(*frame));
  if (extra) extra(cmd, passTimer());
  if (mRenderer) {
    engine::computeToRender(cmd);
    if (mFieldArrows && mFieldActs)
      mRenderer->record(cmd, camera, style, [this](VkCommandBuffer c) { mFieldArrows->record(c); }, stripsDone());
    else
      mRenderer->record(cmd, camera, style, {}, stripsDone());
  }
  endTiming(cmd);
}

void RenderedFrame::recordLiveOver(VkCommandBuffer cmd, const ExtraPasses& extra) {
  if (!mRenderer) throw std::logic_error("RenderedFrame has no renderer");
  mTimer.begin(cmd);
  if (extra) extra(cmd, passTimer());
  engine::computeToRender(cmd);
  mRenderer->recordLiveOver(cmd, stripsDone());
  endTiming(cmd);
}

void RenderedFrame::recordRun(VkCommandBuffer cmd, const compute::Camera& camera, const RenderStyle& style,
                             const ExtraPasses& extra) {
  if (mFrame.motion() != compute::Frame::Motion::Rest)
    throw std::logic_error("RenderedFrame::recordRun: the frame was made to animate");
  record(cmd, 0, extra, camera, style);
}

void RenderedFrame::recordRedraw(VkCommandBuffer cmd, const compute::Camera& camera, const RenderStyle& style,
                                const ExtraPasses& extra) {
  record(cmd, std::nullopt, extra, camera, style);
}

void RenderedFrame::recordAnimationFrame(VkCommandBuffer cmd, std::uint32_t frame, const compute::Camera& camera,
                                        const RenderStyle& style, const ExtraPasses& extra) {
  if (mFrame.motion() == compute::Frame::Motion::Rest) throw std::logic_error("RenderedFrame was made without animation");
  record(cmd, frame, extra, camera, style);
}

std::vector<engine::PassTime> RenderedFrame::run(const compute::Camera& camera, const RenderStyle& style) {
  mContext.submitAndWait([&](VkCommandBuffer cmd) { recordRun(cmd, camera, style); });
  return mTimer.passTimes();
}

std::vector<engine::PassTime> RenderedFrame::redraw(const compute::Camera& camera, const RenderStyle& style) {
  mContext.submitAndWait([&](VkCommandBuffer cmd) { recordRedraw(cmd, camera, style); });
  return mTimer.passTimes();
}

std::vector<engine::PassTime> RenderedFrame::runAnimationFrame(std::uint32_t frame, const compute::Camera& camera,
                                                              const RenderStyle& style) {
  if (mFrame.motion() == compute::Frame::Motion::Rest) // before anything is submitted
    throw std::logic_error("RenderedFrame was made without animation");
  mContext.submitAndWait([&](VkCommandBuffer cmd) { record(cmd, frame, {}, camera, style); });
  return mTimer.passTimes();
}

void RenderedFrame::setLevel(float level) {
  if (level != mLevel) mFormedFrame.reset(); // another level forms other strands
  mLevel = level;
  if (mRenderer) mRenderer->setLevel(level);
  if (mFrame.motion() != compute::Frame::Motion::Rest) mFrame.setLevel(level);
}

void RenderedFrame::formAllStrands() {
  mFrame.setLevel(1.0f);
  mContext.submitAndWait([&](VkCommandBuffer cmd) {
    for (const compute::Frame::Batch& b : mFrame.batches()) b.formation->recordStrands(cmd, nullptr, true);
  });
  if (mRenderer && mFrame.motion() != compute::Frame::Motion::Rest) mFrame.setLevel(mRenderer->level());
}

PictureQuality RenderedFrame::qualityAgainstRibbons(const compute::PreparedScene& prepared,
                                                   const compute::Camera& camera, const RenderStyle& style) {
  const std::vector<std::uint8_t> picture = readPixels();
  const ReferencePictures reference = referencePictures(prepared, camera, style);
  return comparePictures(reference.bare, reference.ribbons, picture);
}

std::vector<std::uint8_t> drawBarePicture(const engine::Context& context, const compute::Mesh& head,
                                          std::uint32_t width, std::uint32_t height, VkSampleCountFlagBits samples,
                                          const compute::Camera& camera, const RenderStyle& style) {
  HairRenderer bare(context, head, std::span<const HairSource>(), width, height, samples, false,
                    StrandPrimitive::Ribbon);
  context.submitAndWait([&](VkCommandBuffer cmd) { bare.record(cmd, camera, style); });
  return bare.readPixels();
}

ReferencePictures drawReferencePictures(const engine::Context& context, const compute::Mesh& head,
                                        std::span<const HairSource> hair, std::uint32_t width, std::uint32_t height,
                                        VkSampleCountFlagBits samples, const compute::Camera& camera,
                                        const RenderStyle& style) {
  HairRenderer reference(context, head, hair, width, height, samples, false, StrandPrimitive::Ribbon);
  context.submitAndWait([&](VkCommandBuffer cmd) { reference.record(cmd, camera, style); });
  return {drawBarePicture(context, head, width, height, samples, camera, style), reference.readPixels()};
}

ReferencePictures RenderedFrame::referencePictures(const compute::PreparedScene& prepared,
                                                   const compute::Camera& camera, const RenderStyle& style) {
  if (!mRenderer) throw std::logic_error("RenderedFrame has no renderer");
  formAllStrands(); // the reference draws every strand
  const HairRenderer& drawn = *mRenderer;
  return drawReferencePictures(mContext, prepared.head->mesh(), hairSources(), drawn.width(), drawn.height(),
                               drawn.samples(), camera, style);
}

std::vector<HairSource> RenderedFrame::hairSources() const {
  std::vector<HairSource> sources;
  std::uint32_t firstStrand = 0;
  for (const compute::Frame::Batch& b : mFrame.batches()) {
    sources.push_back({&b.scene->layout, &b.formation->buffers(), firstStrand});
    firstStrand += b.scene->layout.strandCount();
  }
  return sources;
}

float RenderedFrame::frameSeconds() const {
  if (mFrame.motion() == compute::Frame::Motion::Rest) throw std::logic_error("RenderedFrame was made without animation");
  return mFrame.frameSeconds();
}

std::vector<std::uint8_t> RenderedFrame::readPixels() const {
  if (!mRenderer) throw std::logic_error("RenderedFrame has no renderer");
  return mRenderer->readPixels();
}

std::vector<compute::Pass> RenderedFrame::picturePasses() const {
  if (!mRenderer) return {};
  if (mRenderer->rewritesLineStrips()) return {compute::Pass::LineStrips, compute::Pass::Render};
  return {compute::Pass::Render};
}

compute::StrandSet RenderedFrame::readPoints(bool render) const {
  compute::StrandSet set;
  for (const compute::Frame::Batch& b : mFrame.batches()) {
    const compute::HairBuffers& buffers = b.formation->buffers();
    const auto points = engine::readBufferAs<glm::vec4>(mContext, render ? buffers.renderPoints : buffers.strandPoints);
    for (const gpu::StrandGpu& s : b.scene->layout.strands) {
      const std::uint32_t first = render ? s.firstRenderPoint : s.firstPoint;
      const std::uint32_t count = render ? s.renderPointCount : s.pointCount;
      set.pointCounts.push_back(count);
      for (std::uint32_t i = 0; i < count; ++i) {
        const glm::vec4& p = points[first + i];
        set.points.emplace_back(p);
        set.thickness.push_back(p.w);
      }
    }
  }
  return set;
}

compute::StrandSet RenderedFrame::readStrands() const { return readPoints(true); }

compute::StrandSet RenderedFrame::readControlPoints() const { return readPoints(false); }

} // namespace hs::app
