// Lines drawn with the render points the picture needs (LineDetail.h): the CPU rule on strands
// placed by hand, and line_indices.comp in lockstep with it on a formed hairstyle, at the default
// tolerance, with every point (tolerance 0), from a close view, and at 4 and 8 render points a
// control-point segment.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "Barriers.h"
#include "FormationFixtures.h"
#include "GpuTest.h"
#include "HairRenderer.h"
#include "Head.h"
#include "LineDetail.h"
#include "WispFormation.h"

namespace hs::test {
namespace {

constexpr std::uint32_t kRestart = 0xFFFFFFFFu;

// Screen points of one control-point segment of 4 render points.
std::vector<glm::vec2> segment(glm::vec2 a, glm::vec2 b, float bow) {
  std::vector<glm::vec2> out;
  for (int j = 0; j <= 4; ++j) {
    const float t = static_cast<float>(j) / 4.0f;
    out.push_back(glm::mix(a, b, t) + glm::vec2(0.0f, bow * 4.0f * t * (1.0f - t)));
  }
  return out;
}

TEST(LineDetail, AStraightSegmentKeepsItsEndsAndACurvedOneEveryPoint) {
  const glm::vec2 a(10.0f, 10.0f), b(50.0f, 30.0f);
  EXPECT_EQ(app::lineStride(segment(a, b, 0.0f), 0, 4, 0.3f), 4u);
  // Bowed by 0.5 px at its middle: the middle point stays, the quarter points (0.375 px off the
  // chord, 0.09 px off the halves) go.
  EXPECT_EQ(app::lineStride(segment(a, b, 0.5f), 0, 4, 0.3f), 2u);
  EXPECT_EQ(app::lineStride(segment(a, b, 3.0f), 0, 4, 0.3f), 1u);
  EXPECT_EQ(app::lineStride(segment(a, b, 0.0f), 0, 4, 0.0f), 1u) << "tolerance 0: every point";
  auto behind = segment(a, b, 0.0f);
  behind[2] = glm::vec2(std::nanf(""));
  EXPECT_EQ(app::lineStride(behind, 0, 4, 0.3f), 1u) << "a point behind the eye: every point";
  EXPECT_EQ(app::lineStride(segment(a, b, 0.0f), 0, 3, 0.3f), 3u) << "a stride dividing the samples";
}

TEST(LineDetail, AStripKeepsTheControlPointsAndPadsItsSlot) {
  // One strand of 3 control points, 4 render points a segment (9 points), along x at depth 1: the
  // first segment straight, the second bowed by 10 % of its length.
  gpu::StrandGpu strand{};
  strand.firstRenderPoint = 100;
  strand.renderPointCount = 9;
  strand.pointCount = 3;
  std::vector<glm::vec4> points(109, glm::vec4(0.0f));
  for (int i = 0; i < 9; ++i) {
    const float x = 0.1f * static_cast<float>(i) - 0.4f;
    const float bow = i > 4 ? 0.1f * std::sin(3.14159265f * static_cast<float>(i - 4) / 4.0f) : 0.0f;
    points[100 + i] = glm::vec4(x, bow, -1.0f, 0.001f);
  }
  const glm::mat4 viewProjection(1.0f);
  const auto withW = [](glm::mat4 m) {
    m[2][3] = -1.0f; // w = -z: depth 1
    m[3][3] = 0.0f;
    return m;
  };
  const std::vector<std::uint32_t> strip =
      app::lineStrip(strand, points, withW(viewProjection), glm::vec2(400.0f, 400.0f), 0.3f);
  const std::vector<std::uint32_t> expected = {100, 104, 105, 106, 107, 108, kRestart, kRestart, kRestart, kRestart};
  EXPECT_EQ(strip, expected);
}

class LineDetailGpuTest : public GpuTest {
protected:
  void checkStrips(std::uint32_t samples);
};


void LineDetailGpuTest::checkStrips(std::uint32_t samples) {
  const auto head = compute::makeProceduralHead();
  const auto patch = compute::ScalpPatch::fit(*head);
  const TestHair hair = makeTestHair(patch, {30, 30, 30, 30}, {12, 12, 12, 12}, 4u, true, samples);
  compute::WispFormation formation(context(), hair.layout, patch);
  context().submitAndWait([&](VkCommandBuffer cmd) {
    formation.record(cmd, nullptr);
    engine::computeToRender(cmd);
  });
  const auto points = engine::readBufferAs<glm::vec4>(context(), formation.buffers().renderPoints);
  const std::uint32_t width = 320, height = 240;
  app::HairRenderer renderer(context(), head->mesh(), hair.layout, formation.buffers(), width, height,
                             VK_SAMPLE_COUNT_1_BIT, false, app::StrandPrimitive::Line);
  const compute::StrandLevels levels = compute::strandLevels(hair.layout);
  std::size_t decimated = 0;
  for (const float level : {1.0f, 0.5f})
    for (const float distance : {0.6f, 0.25f})
      for (const float tolerance : {app::kLineTolerancePixels, 0.0f}) {
        SCOPED_TRACE("level " + std::to_string(level) + ", distance " + std::to_string(distance) + ", tolerance " +
                     std::to_string(tolerance));
        renderer.setLevel(level);
        const compute::Camera camera = compute::orbitCamera(head->skull().center, distance, 20.0f, 25.0f,
                                                            static_cast<int>(width), static_cast<int>(height));
        renderer.setLineTolerance(tolerance);
        context().submitAndWait([&](VkCommandBuffer cmd) { renderer.record(cmd, camera, app::RenderStyle{}); });
        const std::vector<std::uint32_t> gpu = renderer.readLineStrips(0);
        compute::Camera view = camera;
        const glm::mat4 viewProjection = view.projection() * view.view();
        const glm::vec2 viewport(static_cast<float>(width), static_cast<float>(height));
        // Where each strand's slot starts among the strips in level order.
        std::vector<std::size_t> levelSlot(hair.layout.strands.size());
        std::size_t end = hair.layout.renderPointCount + hair.layout.strands.size();
        for (std::uint32_t s : levels.order) {
          levelSlot[s] = end;
          end += hair.layout.strands[s].renderPointCount + 1;
        }
        ASSERT_EQ(gpu.size(), end);
        std::size_t ambiguous = 0;
        const std::size_t drawn = levels.drawnAt(level);
        for (std::size_t rank = 0; rank < drawn; ++rank) {
          const std::size_t s = level < 1.0f ? levels.order[rank] : rank;
          const gpu::StrandGpu& strand = hair.layout.strands[s];
          const std::size_t slot = strand.renderPointCount + 1;
          const std::size_t at = level < 1.0f ? levelSlot[s] : strand.firstRenderPoint + s;
          const std::vector<std::uint32_t> strip(gpu.begin() + at, gpu.begin() + at + slot);
          const auto lo = app::lineStrip(strand, points, viewProjection, viewport, std::max(tolerance - 1e-3f, 0.0f));
          const auto hi = app::lineStrip(strand, points, viewProjection, viewport, tolerance > 0.0f ? tolerance + 1e-3f : 0.0f);
          if (lo != hi) {
            ++ambiguous;
            EXPECT_TRUE(strip == lo || strip == hi) << "strand " << s;
          } else {
            EXPECT_EQ(strip, lo) << "strand " << s;
          }
          if (tolerance > 0.0f)
            decimated += static_cast<std::size_t>(std::count(strip.begin(), strip.end(), kRestart)) - 1;
        }
        EXPECT_LE(ambiguous, drawn / 8) << "most strands hold no distance that close";
      }
  EXPECT_GT(decimated, hair.layout.renderPointCount / 4) << "the rule must leave points out of this hairstyle";
}

// line_indices.comp writes every drawn strand's strip as the CPU rule gives it, at a distance and
// close up, and with every point at tolerance 0: at full density every strand's among the strips
// in layout order, at half the strands those of the level's prefix among the strips in level order.
// A control-point segment whose distances come within a rounding of the tolerance may go either way.
TEST_F(LineDetailGpuTest, StripsMatchTheCpuRule) {
  for (const std::uint32_t samples : {4u, 8u}) {
    SCOPED_TRACE("render points per control-point segment " + std::to_string(samples));
    checkStrips(samples);
  }
}

} // namespace
} // namespace hs::test
