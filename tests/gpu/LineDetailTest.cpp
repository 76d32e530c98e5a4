// Lines drawn with the render points the picture needs (LineDetail.h): the CPU rule on strands
// placed by hand (straight, bowed, wavy, a hairpin, a spiral, a point behind the eye), and
// line_indices.comp in lockstep with it on a formed hairstyle, at the default tolerance, with
// every point (tolerance 0), from a close view, and at 4 and 8 render points a control-point
// segment.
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

// The occluder with its ellipsoid `size` times as large, from the same eye.
app::LineOccluder resized(const app::LineOccluder& occluder, float size) {
  if (!occluder.active) return occluder;
  const glm::vec3 center = -occluder.offset / occluder.scale;
  const glm::vec3 eye = (occluder.eye - occluder.offset) / occluder.scale;
  app::LineOccluder out = occluder;
  out.scale = occluder.scale / size;
  out.offset = -center * out.scale;
  out.eye = eye * out.scale + out.offset;
  return out;
}

float distanceToSegment(glm::vec2 p, glm::vec2 a, glm::vec2 b) {
  const glm::vec2 d = b - a;
  const float t = glm::clamp(glm::dot(p - a, d) / std::max(glm::dot(d, d), 1e-12f), 0.0f, 1.0f);
  return glm::length(p - a - t * d);
}

// n points from a to b, bowed sideways by `bow` pixels at the middle.
std::vector<glm::vec2> arc(glm::vec2 a, glm::vec2 b, float bow, int n) {
  std::vector<glm::vec2> out;
  const glm::vec2 d = glm::normalize(b - a);
  for (int j = 0; j < n; ++j) {
    const float t = static_cast<float>(j) / static_cast<float>(n - 1);
    out.push_back(glm::mix(a, b, t) + glm::vec2(-d.y, d.x) * (bow * 4.0f * t * (1.0f - t)));
  }
  return out;
}

TEST(LineDetail, AStraightRunKeepsItsEndsAndACurveWhatItsBowNeeds) {
  const glm::vec2 a(10.0f, 10.0f), b(90.0f, 50.0f);
  EXPECT_EQ(app::keptLinePoints(arc(a, b, 0.0f, 33), 0.5f), (std::vector<std::uint32_t>{0, 32}));
  EXPECT_EQ(app::keptLinePoints(arc(a, b, 0.3f, 33), 0.5f).size(), 2u) << "a bow within the tolerance";
  const std::size_t bowed = app::keptLinePoints(arc(a, b, 4.0f, 33), 0.5f).size();
  EXPECT_GT(bowed, 2u);
  EXPECT_LT(bowed, 33u);
  EXPECT_GT(app::keptLinePoints(arc(a, b, 4.0f, 33), 0.1f).size(), bowed) << "a finer tolerance keeps more";
  EXPECT_EQ(app::keptLinePoints(arc(a, b, 0.0f, 33), 0.0f).size(), 33u) << "tolerance 0: every point";
  EXPECT_EQ(app::keptLinePoints(arc(a, b, 0.0f, 1), 0.5f), (std::vector<std::uint32_t>{0}));
  auto behind = arc(a, b, 0.0f, 33);
  behind[16] = glm::vec2(std::nanf(""));
  EXPECT_EQ(app::keptLinePoints(behind, 0.5f), (std::vector<std::uint32_t>{0, 15, 16, 17, 32}))
      << "a point behind the eye and its neighbours stay";
}

TEST(LineDetail, EveryPointLeftOutLiesWithinTheToleranceOfItsChord) {
  // A wavy strand, a hairpin and a spiral: every point left out is within the tolerance of the
  // chord between the kept points around it (at most the tolerance past its end: sqrt 2 times).
  std::vector<std::vector<glm::vec2>> strands;
  std::vector<glm::vec2> wave, hairpin, spiral;
  for (int j = 0; j < 200; ++j) {
    const float t = static_cast<float>(j);
    wave.emplace_back(t * 0.9f, 6.0f * std::sin(t * 0.11f) + 0.3f * std::sin(t * 1.7f));
    hairpin.emplace_back(j < 100 ? t : 199.0f - t, j < 100 ? 0.0f : 0.8f);
    spiral.emplace_back(glm::vec2(std::cos(t * 0.2f), std::sin(t * 0.2f)) * (2.0f + 0.3f * t));
  }
  strands = {wave, hairpin, spiral};
  for (const float tolerance : {0.3f, 0.5f, 2.0f})
    for (std::size_t s = 0; s < strands.size(); ++s) {
      const auto& screen = strands[s];
      const std::vector<std::uint32_t> kept = app::keptLinePoints(screen, tolerance);
      ASSERT_GE(kept.size(), 2u);
      EXPECT_EQ(kept.front(), 0u);
      EXPECT_EQ(kept.back(), screen.size() - 1);
      EXPECT_LT(kept.size(), screen.size()) << "strand " << s << " leaves points out";
      for (std::size_t c = 0; c + 1 < kept.size(); ++c) {
        ASSERT_LT(kept[c], kept[c + 1]);
        for (std::uint32_t k = kept[c] + 1; k < kept[c + 1]; ++k)
          EXPECT_LE(distanceToSegment(screen[k], screen[kept[c]], screen[kept[c + 1]]), tolerance * 1.4143f)
              << "strand " << s << ", tolerance " << tolerance << ", point " << k;
      }
    }
  const std::vector<std::uint32_t> pin = app::keptLinePoints(hairpin, 0.5f);
  EXPECT_NE(std::find(pin.begin(), pin.end(), 99u), pin.end()) << "the hairpin's turn stays";
}

TEST(LineDetail, AStripHoldsItsKeptPointsAndPadsItsSlot) {
  // One strand of 9 render points along x at depth 1: straight, then bowed by 10 % of its length.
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
  glm::mat4 viewProjection(1.0f);
  viewProjection[2][3] = -1.0f; // w = -z: depth 1
  viewProjection[3][3] = 0.0f;
  const std::vector<std::uint32_t> strip =
      app::lineStrip(strand, points, viewProjection, glm::vec2(400.0f, 400.0f), 0.5f);
  std::vector<glm::vec2> screen;
  for (int i = 0; i < 9; ++i) screen.push_back(glm::vec2(points[100 + i]) * 200.0f);
  std::vector<std::uint32_t> expected = app::keptLinePoints(screen, 0.5f);
  for (std::uint32_t& k : expected) k += 100;
  EXPECT_EQ(expected.front(), 100u);
  EXPECT_EQ(expected[1], 104u) << "the straight half is one chord";
  expected.resize(10, kRestart);
  EXPECT_EQ(strip, expected);
}

TEST(LineDetail, TheOccluderHidesWhatLiesBehindItsShrunkEllipsoid) {
  // A ball of radius 0.1 at the origin, seen from 1 unit away along +z; 1000 pixels a unit at unit
  // depth, so a pixel is 1.1 mm at the ball's far side.
  const compute::Ellipsoid ball{glm::vec3(0.0f), glm::vec3(0.1f)};
  const compute::Bounds bounds{glm::vec3(-0.1f), glm::vec3(0.1f)};
  const glm::vec3 eye(0.0f, 0.0f, 1.0f);
  const app::LineOccluder occluder = app::lineOccluder(ball, bounds, eye, 1000.0f, 1.0f);
  ASSERT_TRUE(occluder.active);
  EXPECT_TRUE(app::hiddenBy(occluder, glm::vec3(0.0f, 0.0f, -0.2f))) << "straight behind";
  EXPECT_TRUE(app::hiddenBy(occluder, glm::vec3(0.05f, 0.03f, -0.12f))) << "behind, off centre";
  EXPECT_FALSE(app::hiddenBy(occluder, glm::vec3(0.0f, 0.0f, 0.2f))) << "in front";
  EXPECT_FALSE(app::hiddenBy(occluder, glm::vec3(0.0f, 0.0f, -0.05f))) << "inside the ball, before its far side";
  EXPECT_FALSE(app::hiddenBy(occluder, glm::vec3(0.2f, 0.0f, -0.2f))) << "beside it";
  // Just inside the silhouette: within the pixels a line fills of the rim, so not hidden.
  const float rim = 0.1f * 1.2f / std::sqrt(1.0f - 0.01f); // the silhouette's radius at depth 1.2
  EXPECT_FALSE(app::hiddenBy(occluder, glm::vec3(rim * 0.995f, 0.0f, -0.2f)));
  EXPECT_TRUE(app::hiddenBy(occluder, glm::vec3(rim * 0.8f, 0.0f, -0.2f)));
  // Wider lines need more of the ball around them.
  const app::LineOccluder wide = app::lineOccluder(ball, bounds, eye, 1000.0f, 16.0f);
  EXPECT_FALSE(app::hiddenBy(wide, glm::vec3(rim * 0.8f, 0.0f, -0.2f)));
  EXPECT_TRUE(app::hiddenBy(wide, glm::vec3(0.0f, 0.0f, -0.2f)));
  // Nothing hidden: no ellipsoid, an eye inside the head's bounds, lines too wide for the ball.
  EXPECT_FALSE(app::lineOccluder(std::nullopt, bounds, eye, 1000.0f, 1.0f).active);
  EXPECT_FALSE(app::lineOccluder(ball, bounds, glm::vec3(0.0f, 0.0f, 0.09f), 1000.0f, 1.0f).active);
  EXPECT_FALSE(app::lineOccluder(ball, bounds, eye, 1000.0f, 100.0f).active);
  EXPECT_FALSE(app::hiddenBy(app::LineOccluder{}, glm::vec3(0.0f, 0.0f, -0.2f)));
}

TEST(LineDetail, AStripDrawsFromTheFirstSegmentNotHiddenToTheLast) {
  const std::vector<std::uint32_t> kept{0, 2, 4, 6, 8, 10};
  const auto hide = [](std::initializer_list<int> points) {
    std::vector<bool> hidden(11, false);
    for (int p : points) hidden[static_cast<std::size_t>(p)] = true;
    return hidden;
  };
  using Points = std::vector<std::uint32_t>;
  EXPECT_EQ(app::drawnLinePoints(kept, hide({})), kept);
  EXPECT_EQ(app::drawnLinePoints(kept, hide({0, 1, 2, 3, 4})), (Points{4, 6, 8, 10})) << "a hidden root";
  EXPECT_EQ(app::drawnLinePoints(kept, hide({6, 8, 10})), (Points{0, 2, 4, 6})) << "a hidden tip";
  EXPECT_EQ(app::drawnLinePoints(kept, hide({0, 4, 8})), kept) << "no segment hidden at both ends";
  EXPECT_EQ(app::drawnLinePoints(kept, hide({2, 4, 6})), kept) << "a hidden middle stays: one run";
  EXPECT_EQ(app::drawnLinePoints(kept, hide({0, 2, 4, 6, 8, 10})), Points{}) << "all hidden";
  EXPECT_EQ(app::drawnLinePoints(Points{3}, hide({})), Points{}) << "one point draws no segment";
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
  std::size_t decimated = 0, trimmed = 0; // trimmed: strips the head's stand-in shortened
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
        const app::LineOccluder occluder = renderer.lineOccluder(0);
        EXPECT_TRUE(occluder.active) << "the head hides what is behind it from here";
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
        std::uint64_t segments = 0; // in the drawn strips
        const std::size_t drawn = levels.drawnAt(level);
        for (std::size_t rank = 0; rank < drawn; ++rank) {
          const std::size_t s = level < 1.0f ? levels.order[rank] : rank;
          const gpu::StrandGpu& strand = hair.layout.strands[s];
          const std::size_t slot = strand.renderPointCount + 1;
          const std::size_t at = level < 1.0f ? levelSlot[s] : strand.firstRenderPoint + s;
          const std::vector<std::uint32_t> strip(gpu.begin() + at, gpu.begin() + at + slot);
          // The strips a rounding of the tolerance or of the occluder's size either way would give.
          std::vector<std::vector<std::uint32_t>> rounded;
          for (const float t : {std::max(tolerance - 2e-4f, 0.0f), tolerance > 0.0f ? tolerance + 2e-4f : 0.0f})
            for (const float size : {1.0f - 1e-5f, 1.0f + 1e-5f})
              rounded.push_back(app::lineStrip(strand, points, viewProjection, viewport, t, resized(occluder, size)));
          if (std::any_of(rounded.begin(), rounded.end(), [&](const auto& r) { return r != rounded.front(); })) {
            ++ambiguous;
            EXPECT_NE(std::find(rounded.begin(), rounded.end(), strip), rounded.end()) << "strand " << s;
          } else {
            EXPECT_EQ(strip, rounded.front()) << "strand " << s;
          }
          if (rounded.front() != app::lineStrip(strand, points, viewProjection, viewport, tolerance)) ++trimmed;
          const auto kept = static_cast<std::size_t>(std::count_if(strip.begin(), strip.end(), [](std::uint32_t i) { return i != kRestart; }));
          if (tolerance > 0.0f) decimated += strand.renderPointCount - kept;
          segments += kept > 0 ? kept - 1 : 0;
        }
        EXPECT_LE(ambiguous, drawn / 8) << "most strands hold no distance that close";
        EXPECT_EQ(renderer.lineSegments(), segments) << "the segments the renderer counts are the drawn strips'";
      }
  EXPECT_GT(decimated, hair.layout.renderPointCount / 4) << "the rule must leave points out of this hairstyle";
  EXPECT_GT(trimmed, hair.layout.strands.size() / 4) << "the head must hide segments of this hairstyle from these views";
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

// Leaving out what the head hides changes no pixel: the pictures with and without it are the same,
// from the front, the side and behind, at full density and at a quarter of the strands (lines four
// pixels wide), while the strips hold fewer segments.
TEST_F(LineDetailGpuTest, LeavingOutWhatTheHeadHidesChangesNoPixel) {
  const auto head = compute::makeProceduralHead();
  const auto patch = compute::ScalpPatch::fit(*head);
  const TestHair hair = makeTestHair(patch, {30, 30, 30, 30}, {12, 12, 12, 12}, 4u, true, 4u);
  compute::WispFormation formation(context(), hair.layout, patch);
  context().submitAndWait([&](VkCommandBuffer cmd) {
    formation.record(cmd, nullptr);
    engine::computeToRender(cmd);
  });
  const std::uint32_t width = 320, height = 240;
  app::HairRenderer renderer(context(), head->mesh(), hair.layout, formation.buffers(), width, height,
                             VK_SAMPLE_COUNT_1_BIT, false, app::StrandPrimitive::Line);
  ASSERT_TRUE(renderer.headOccluder().has_value()) << "the built-in head encloses a volume";
  std::uint64_t with = 0, without = 0; // segments drawn
  for (const float level : {1.0f, 0.25f})
    for (const float azimuth : {20.0f, 110.0f, 200.0f}) {
      SCOPED_TRACE("level " + std::to_string(level) + ", azimuth " + std::to_string(azimuth));
      renderer.setLevel(level);
      const compute::Camera camera = compute::orbitCamera(head->skull().center, 0.5f, azimuth, 15.0f,
                                                          static_cast<int>(width), static_cast<int>(height));
      const auto draw = [&](bool occlusion) {
        renderer.setLineOcclusion(occlusion);
        context().submitAndWait([&](VkCommandBuffer cmd) { renderer.record(cmd, camera, app::RenderStyle{}); });
        return renderer.readPixels();
      };
      const std::vector<std::uint8_t> occluded = draw(true);
      const std::uint64_t segments = renderer.lineSegments();
      const std::vector<std::uint8_t> whole = draw(false);
      without += renderer.lineSegments();
      with += segments;
      ASSERT_EQ(occluded.size(), whole.size());
      std::size_t differing = 0;
      for (std::size_t i = 0; i < whole.size(); ++i) differing += occluded[i] != whole[i];
      EXPECT_EQ(differing, 0u) << "bytes of the picture that differ";
    }
  EXPECT_LT(with, without) << "the strips leave out segments the head hides";
}

} // namespace
} // namespace hs::test
