// The wisp growing under the pen: after every update — the stroke longer, shorter, at the longest
// skeleton a layout takes — LiveWisp's render points are the CPU reference formation of that
// update's layout (spiral roots, frames, offsets, fuzziness, spline, head collision), so nothing of
// an earlier, longer skeleton is left in what is drawn. Strokes are the demo hairstyle's, captured
// the way the window captures them.
#include <gtest/gtest.h>

#include "Buffer.h"
#include "DemoScene.h"
#include "GpuTest.h"
#include "HeadDistanceField.h"
#include "LiveWisp.h"
#include "RenderedFrame.h"
#include "PreparedScene.h"
#include "CollisionReference.h"
#include "FormationReference.h"

namespace hs::test {
namespace {

namespace reference = compute::reference;

class LiveWispTest : public GpuTest {
protected:
  LiveWispTest()
      : mScene(compute::makeDemoScene()), mHead(compute::loadHead(mScene.head)),
        mPatch(compute::ScalpPatch::fit(*mHead, mScene.head.scalp)),
        mField(*mHead, static_cast<int>(mScene.physics.distanceResolution)) {}

  // The first `samples` samples of the demo's wisp `index`, captured as the window does.
  compute::CapturedWisp strokeSoFar(std::size_t index, std::size_t samples) const {
    compute::Stroke stroke = *mScene.wisps.at(index).stroke;
    stroke.samples.resize(std::min(samples, stroke.samples.size()));
    return compute::StrokeCapture(*mHead, mPatch, mScene.style, mScene.capture).capture(stroke);
  }

  float margin() const { return 0.005f * mHead->skull().radius; } // RenderedFrame::renderCollisionMargin

  // The reference formation of `layout`, render points pushed out of the head.
  std::vector<glm::vec4> referenceRenderPoints(const compute::HairLayout& layout) const {
    const auto roots = reference::spiralRoots(layout, mPatch);
    const auto frames = reference::skeletonFrames(layout, roots);
    auto points = reference::imitatorOffsets(layout, roots, frames);
    reference::fuzziness(layout, points);
    std::vector<float> noLengths;
    reference::walkStrands(layout, points, gpu::kLengthsFree, noLengths, &mField, margin());
    auto render = reference::splineExpand(layout, points);
    reference::headCollision(layout.strands, render, mField, margin());
    return render;
  }

  void expectFormedAsReference(app::LiveWisp& live, const char* what) {
    context().submitAndWait([&](VkCommandBuffer cmd) { live.record(cmd, nullptr); });
    const compute::HairLayout& layout = live.layout();
    const auto expected = referenceRenderPoints(layout);
    const auto all = live.buffers().readRenderPoints(context());
    ASSERT_GE(all.size(), expected.size()) << what;
    float worst = 0.0f;
    for (const gpu::StrandGpu& s : layout.strands)
      for (std::uint32_t i = 0; i < s.renderPointCount; ++i) {
        const glm::vec4 d = all[s.firstRenderPoint + i] - expected[s.firstRenderPoint + i];
        worst = std::max(worst, std::max(glm::length(glm::vec3(d)), std::abs(d.w)));
      }
    EXPECT_LT(worst, 5e-5f) << what << ": largest difference from the reference";
  }

  compute::WispStyle style(std::uint32_t strands) const {
    compute::WispStyle s;
    s.strandCount = strands;
    s.seed = 99;
    return s;
  }

  compute::Scene mScene;
  std::unique_ptr<compute::Head> mHead;
  compute::ScalpPatch mPatch;
  compute::HeadDistanceField mField;
};

TEST_F(LiveWispTest, EveryUpdateFormsAsTheReference) {
  const std::size_t samples = mScene.wisps[0].stroke->samples.size();
  ASSERT_GE(samples, 6u);
  const compute::CapturedWisp third = strokeSoFar(0, samples / 3 + 1);
  const compute::CapturedWisp whole = strokeSoFar(0, samples);
  ASSERT_LT(third.points.size(), whole.points.size());

  app::LiveWisp live(context(), mPatch, mField, margin(), compute::formationSettings(mScene), third, style(60));
  EXPECT_EQ(live.strandCount(), 60u);
  expectFormedAsReference(live, "a third of the stroke");
  live.update(whole, style(60));
  expectFormedAsReference(live, "the whole stroke");
  live.update(third, style(60)); // shorter again (a stroke captured anew can lose points)
  expectFormedAsReference(live, "shorter again");
  // Another wisp's stroke in the same buffers: another root, other pressures.
  live.update(strokeSoFar(1, 1000), style(60));
  expectFormedAsReference(live, "another stroke");
}

TEST_F(LiveWispTest, TheLongestSkeletonFits) {
  // A straight skeleton of kMaxControlPoints points from a root on the patch, along its normal.
  compute::CapturedWisp longest;
  longest.rootUV = {0.5f, 0.5f};
  const glm::vec3 root = mPatch.position(longest.rootUV);
  const glm::vec3 normal = mPatch.normal(longest.rootUV);
  for (std::uint32_t i = 0; i < gpu::kMaxControlPoints; ++i)
    longest.points.push_back({root + normal * (0.004f * static_cast<float>(i)), 0.002f, i > 10 ? 0.5f : 0.0f});
  app::LiveWisp live(context(), mPatch, mField, margin(), compute::formationSettings(mScene), strokeSoFar(0, 3),
                     style(40));
  live.update(longest, style(40));
  EXPECT_EQ(live.layout().controlPoints.size(), gpu::kMaxControlPoints);
  expectFormedAsReference(live, "the longest skeleton");
}

TEST_F(LiveWispTest, ADifferentStrandCountIsRefused) {
  app::LiveWisp live(context(), mPatch, mField, margin(), compute::formationSettings(mScene), strokeSoFar(0, 4),
                     style(30));
  EXPECT_THROW(live.update(strokeSoFar(0, 6), style(31)), std::invalid_argument);
}

} // namespace
} // namespace hs::test
