// Drawn strands do not stretch: through the demo hairstyle's gust, every formed strand — skeletons
// and imitators — keeps the length its control points have at rest (kept by the follow-the-leader
// walk, strand_lengths.glsl), and its render points (the spline through them and the head
// collision after it) stay close to theirs. The same run with the rule released shows what it
// corrects: the strands the skeletons and carried offsets make on their own stretch by tens of
// percent.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>
#include <glm/glm.hpp>

#include "Buffer.h"
#include "DemoScene.h"
#include "Frame.h"
#include "GpuTest.h"
#include "HeadDistanceBuffers.h"
#include "PreparedScene.h"
#include "WispFormation.h"

namespace hs::test {
namespace {

// Length of each strand's polyline, its points read from `points` at the strand's first point.
std::vector<float> strandLengths(const compute::HairLayout& layout, const std::vector<glm::vec4>& points,
                                 bool renderPoints) {
  std::vector<float> lengths;
  lengths.reserve(layout.strands.size());
  for (const gpu::StrandGpu& s : layout.strands) {
    const std::uint32_t first = renderPoints ? s.firstRenderPoint : s.firstPoint;
    const std::uint32_t count = renderPoints ? s.renderPointCount : s.pointCount;
    float length = 0.0f;
    for (std::uint32_t i = 1; i < count; ++i)
      length += glm::length(glm::vec3(points[first + i]) - glm::vec3(points[first + i - 1]));
    lengths.push_back(length);
  }
  return lengths;
}

struct LengthErrors {
  float skeletons = 0.0f; // largest |length / rest - 1| of a skeleton strand
  float imitators = 0.0f;
  std::size_t worstStrand = 0;
  float worstLength = 0.0f, worstRest = 0.0f;
  void add(const compute::HairLayout& layout, const std::vector<float>& lengths, const std::vector<float>& rest) {
    for (std::size_t i = 0; i < lengths.size(); ++i) {
      if (rest[i] <= 0.0f) continue;
      float& worst = layout.strands[i].imitatorIndex == 0 ? skeletons : imitators;
      const float e = std::abs(lengths[i] / rest[i] - 1.0f);
      if (e > std::max(skeletons, imitators)) worstStrand = i, worstLength = lengths[i], worstRest = rest[i];
      worst = std::max(worst, e);
    }
  }
};

class StrandLengthsTest : public GpuTest {};

TEST_F(StrandLengthsTest, EveryStrandKeepsItsRestLengthThroughTheDemoGust) {
  const compute::Scene scene = compute::makeDemoScene();
  compute::PreparedScene prepared = compute::prepareScene(scene, "demo");
  const compute::HairLayout& layout = prepared.layout;
  const compute::HeadDistanceBuffers head(context(), *prepared.distance);
  const float margin = scene.physics.collisionMargin;

  const compute::Frame rest(context(), prepared, scene, compute::Frame::Motion::Rest, head, margin);
  ASSERT_EQ(rest.batches().size(), 1u) << "the demo fits one binding";
  context().submitAndWait([&](VkCommandBuffer cmd) { rest.record(cmd, nullptr, 0); });
  const compute::HairBuffers& restBuffers = rest.batches().front().formation->buffers();
  const auto restStrand = strandLengths(layout, engine::readBufferAs<glm::vec4>(context(), restBuffers.strandPoints), false);
  const auto restRender = strandLengths(layout, restBuffers.readRenderPoints(context()), true);

  const compute::Frame kept(context(), prepared, scene, compute::Frame::Motion::Physics, head, margin);
  const compute::Frame loose(context(), prepared, scene, compute::Frame::Motion::Physics, head, margin);
  ASSERT_TRUE(kept.batches().front().formation->keepsLengths());
  loose.batches().front().formation->releaseLengths();
  const compute::HairBuffers& keptBuffers = kept.batches().front().formation->buffers();
  const compute::HairBuffers& looseBuffers = loose.batches().front().formation->buffers();

  // Through the gust (0.25 s to 0.75 s) and a quarter second after it.
  const auto frames = static_cast<std::uint32_t>(std::ceil(1.0f * scene.physics.frameRate));
  LengthErrors keptStrand, keptRender, looseStrand, looseRender;
  double moved = 0.0;
  std::size_t movedCount = 0;
  for (std::uint32_t f = 0; f < frames; ++f) {
    context().submitAndWait([&](VkCommandBuffer cmd) {
      kept.record(cmd, nullptr, f);
      loose.record(cmd, nullptr, f);
    });
    const auto keptPoints = keptBuffers.readRenderPoints(context());
    const auto loosePoints = looseBuffers.readRenderPoints(context());
    keptStrand.add(layout, strandLengths(layout, engine::readBufferAs<glm::vec4>(context(), keptBuffers.strandPoints), false),
                   restStrand);
    keptRender.add(layout, strandLengths(layout, keptPoints, true), restRender);
    looseStrand.add(layout, strandLengths(layout, engine::readBufferAs<glm::vec4>(context(), looseBuffers.strandPoints), false),
                   restStrand);
    looseRender.add(layout, strandLengths(layout, loosePoints, true), restRender);
    for (std::size_t i = 0; i < keptPoints.size(); ++i)
      moved += static_cast<double>(glm::length(glm::vec3(keptPoints[i]) - glm::vec3(loosePoints[i])));
    movedCount += keptPoints.size();
  }
  std::printf("[ measured ] demo gust, %u frames, %zu strands: largest strand length error kept: control points "
              "%.3g (skeletons) %.3g (imitators), render points %.3g / %.3g; loose: control points %.3g / %.3g, "
              "render points %.3g / %.3g; mean render point shift from loose %.3g m\n",
              frames, layout.strands.size(), static_cast<double>(keptStrand.skeletons),
              static_cast<double>(keptStrand.imitators), static_cast<double>(keptRender.skeletons),
              static_cast<double>(keptRender.imitators), static_cast<double>(looseStrand.skeletons),
              static_cast<double>(looseStrand.imitators), static_cast<double>(looseRender.skeletons),
              static_cast<double>(looseRender.imitators), moved / static_cast<double>(movedCount));
  std::printf("[ measured ] worst kept render strand %zu (imitator %u of wisp %u): %.4g m, rest %.4g m; worst loose "
              "control strand %zu: %.4g m, rest %.4g m\n",
              keptRender.worstStrand, layout.strands[keptRender.worstStrand].imitatorIndex,
              layout.strands[keptRender.worstStrand].wisp, static_cast<double>(keptRender.worstLength),
              static_cast<double>(keptRender.worstRest), looseStrand.worstStrand,
              static_cast<double>(looseStrand.worstLength), static_cast<double>(looseStrand.worstRest));
  EXPECT_LE(keptStrand.skeletons, 1e-4f);
  EXPECT_LE(keptStrand.imitators, 1e-4f);
  // The render points are the spline through the kept control points, whose length follows the
  // turns between segments as well as their lengths, and the head's push of the few that dip in.
  EXPECT_LE(keptRender.skeletons, 0.02f);
  EXPECT_LE(keptRender.imitators, 0.1f);
  EXPECT_GT(looseStrand.imitators, 0.02f) << "the gust must bend the hair enough to stretch loose strands";
}

} // namespace
} // namespace hs::test
