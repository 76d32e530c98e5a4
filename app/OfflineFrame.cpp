#include "OfflineFrame.h"

#include "Barriers.h"
#include "Buffer.h"
#include "Context.h"

namespace hs::app {

OfflineFrame::OfflineFrame(const engine::Context& context, const compute::PreparedScene& scene,
                           std::optional<glm::uvec2> pictureSize)
    : mContext(context), mScene(scene), mFormation(context, scene.layout, scene.patch),
      mTimer(context, compute::WispFormation::kPassCount + 1) {
  if (pictureSize) mRenderer.emplace(context, scene.head->mesh(), mFormation.buffers(), pictureSize->x, pictureSize->y);
}

std::vector<engine::PassTime> OfflineFrame::run(const compute::Camera& camera, const RenderStyle& style) {
  mContext.submitAndWait([&](VkCommandBuffer cmd) {
    mTimer.begin(cmd);
    mFormation.record(cmd, &mTimer);
    if (mRenderer) {
      engine::computeToVertex(cmd);
      mRenderer->record(cmd, camera, style);
      mTimer.mark(cmd, "render");
    }
  });
  return mTimer.passTimes();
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

} // namespace hs::app
