#include "OfflineFrame.h"

#include <algorithm>
#include <stdexcept>

#include "Barriers.h"
#include "Buffer.h"
#include "Context.h"

namespace hs::app {

// Rendered strands rest on the skin, not in it: half a percent of the skull radius (0.44 mm on the
// built-in head), thinner than the physical masses' margin, which keeps whole segments clear.
float OfflineFrame::renderCollisionMargin(const compute::PreparedScene& prepared) {
  return 0.005f * prepared.head->skull().radius;
}

OfflineFrame::OfflineFrame(const engine::Context& context, const compute::PreparedScene& prepared,
                           const compute::Scene& scene, std::optional<PictureOptions> picture, bool animate)
    : mContext(context), mScene(prepared), mHeadDistance(context, *prepared.distance),
      mFormation(context, prepared.layout, prepared.patch, &mHeadDistance, renderCollisionMargin(prepared)),
      // The hair's passes, the extra passes' one mark, the render.
      mTimer(context, compute::WispFormation::kPassCount +
                          std::max(compute::Simulation::kPassCount, compute::KeyFramePlayer::kPassCount) + 2) {
  const bool showField = picture && picture->showField;
  if (showField && (!animate || prepared.keyFrames))
    throw std::invalid_argument("showing the force field needs an animated, rendered physics scene");
  if (animate && prepared.keyFrames)
    mPlayer.emplace(context, prepared, scene, mFormation, mHeadDistance);
  else if (animate)
    mSimulation.emplace(context, prepared, scene, mFormation, *prepared.distance, mHeadDistance);
  if (picture)
    mRenderer.emplace(context, prepared.head->mesh(), prepared.layout, mFormation.buffers(), picture->size.x,
                      picture->size.y, picture->samples, picture->keepBackground);
  if (showField)
    mFieldArrows.emplace(context, *mRenderer, mSimulation->field().buffers(),
                         FieldArrowRenderer::maxStrength(prepared.forceSegments));
}

void OfflineFrame::record(VkCommandBuffer cmd, const std::function<void(VkCommandBuffer)>& passes,
                          const ExtraPasses& extra, const compute::Camera& camera, const RenderStyle& style) {
  mTimer.begin(cmd);
  if (passes) passes(cmd);
  if (extra) extra(cmd, &mTimer);
  if (mRenderer) {
    engine::computeToVertex(cmd);
    if (mFieldArrows)
      mRenderer->record(cmd, camera, style, [this](VkCommandBuffer c) { mFieldArrows->record(c); });
    else
      mRenderer->record(cmd, camera, style);
    mTimer.mark(cmd, "render");
  }
}

void OfflineFrame::recordLiveOver(VkCommandBuffer cmd, const ExtraPasses& extra) {
  if (!mRenderer) throw std::logic_error("OfflineFrame has no renderer");
  mTimer.begin(cmd);
  if (extra) extra(cmd, &mTimer);
  engine::computeToVertex(cmd);
  mRenderer->recordLiveOver(cmd);
  mTimer.mark(cmd, "render");
}

std::function<void(VkCommandBuffer)> OfflineFrame::animationPasses(std::uint32_t frame) {
  if (mPlayer) return [this, frame](VkCommandBuffer cmd) { mPlayer->recordFrame(cmd, &mTimer, frame); };
  if (!mSimulation) throw std::logic_error("OfflineFrame was made without animation");
  return [this, frame](VkCommandBuffer cmd) { mSimulation->recordFrame(cmd, &mTimer, frame); };
}

void OfflineFrame::recordRun(VkCommandBuffer cmd, const compute::Camera& camera, const RenderStyle& style,
                             const ExtraPasses& extra) {
  record(cmd, [this](VkCommandBuffer c) { mFormation.record(c, &mTimer); }, extra, camera, style);
}

void OfflineFrame::recordRedraw(VkCommandBuffer cmd, const compute::Camera& camera, const RenderStyle& style,
                                const ExtraPasses& extra) {
  record(cmd, {}, extra, camera, style);
}

void OfflineFrame::recordAnimationFrame(VkCommandBuffer cmd, std::uint32_t frame, const compute::Camera& camera,
                                        const RenderStyle& style, const ExtraPasses& extra) {
  record(cmd, animationPasses(frame), extra, camera, style);
}

std::vector<engine::PassTime> OfflineFrame::run(const compute::Camera& camera, const RenderStyle& style) {
  mContext.submitAndWait([&](VkCommandBuffer cmd) { recordRun(cmd, camera, style); });
  return mTimer.passTimes();
}

std::vector<engine::PassTime> OfflineFrame::runAnimationFrame(std::uint32_t frame, const compute::Camera& camera,
                                                              const RenderStyle& style) {
  const auto passes = animationPasses(frame); // throws before anything is submitted
  mContext.submitAndWait([&](VkCommandBuffer cmd) { record(cmd, passes, {}, camera, style); });
  return mTimer.passTimes();
}

float OfflineFrame::frameSeconds() const {
  if (mPlayer) return mPlayer->frameSeconds();
  if (!mSimulation) throw std::logic_error("OfflineFrame was made without animation");
  return mSimulation->frameSeconds();
}

std::vector<std::uint8_t> OfflineFrame::readPixels() const {
  if (!mRenderer) throw std::logic_error("OfflineFrame has no renderer");
  return mRenderer->readPixels();
}

compute::StrandSet OfflineFrame::readStrands() const {
  const auto points = engine::readBufferAs<glm::vec4>(mContext, mFormation.buffers().renderPoints);
  compute::StrandSet set;
  set.pointCounts.reserve(mScene.layout.strands.size());
  set.points.reserve(points.size());
  set.thickness.reserve(points.size());
  for (const gpu::StrandGpu& s : mScene.layout.strands) {
    set.pointCounts.push_back(s.renderPointCount);
    for (std::uint32_t i = 0; i < s.renderPointCount; ++i) {
      const glm::vec4& p = points[s.firstRenderPoint + i];
      set.points.emplace_back(p);
      set.thickness.push_back(p.w);
    }
  }
  return set;
}

compute::StrandSet OfflineFrame::readControlPoints() const {
  const auto points = engine::readBufferAs<glm::vec4>(mContext, mFormation.buffers().strandPoints);
  compute::StrandSet set;
  set.pointCounts.reserve(mScene.layout.strands.size());
  set.points.reserve(points.size());
  set.thickness.reserve(points.size());
  for (const gpu::StrandGpu& s : mScene.layout.strands) {
    set.pointCounts.push_back(s.pointCount);
    for (std::uint32_t i = 0; i < s.pointCount; ++i) {
      const glm::vec4& p = points[s.firstPoint + i];
      set.points.emplace_back(p);
      set.thickness.push_back(p.w);
    }
  }
  return set;
}

} // namespace hs::app
