// Loop gestures (§3.4): which crossings of a 2D stroke count as curls, and the helix a loop becomes.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <glm/glm.hpp>

#include "LoopGesture.h"

using hs::compute::findLoops;
using hs::compute::Loop;
using hs::compute::loopHelix;
using hs::compute::loopToHelix;

namespace {

constexpr float kPi = std::numbers::pi_v<float>;

// A downward pen stroke (screen y grows down) with curls: the prolate trochoid
// (r (1 - cos a), b a + r sin a) loops once per 2 pi of a when r > b. Its self-crossing of the
// first loop is where sin a = b (pi - a) / r, at height b pi.
struct Trochoid {
  float r = 30.0f;
  float b = 12.0f;
  glm::vec2 origin{200.0f, 100.0f};
  glm::vec2 at(float a) const { return origin + glm::vec2(r * (1.0f - std::cos(a)), b * a + r * std::sin(a)); }
  // The a in (0, pi) where the first loop closes.
  float crossingParameter() const {
    float lo = 1e-4f;
    float hi = kPi - 1e-4f;
    for (int k = 0; k < 60; ++k) {
      const float mid = 0.5f * (lo + hi);
      if (std::sin(mid) - b * (kPi - mid) / r > 0.0f) hi = mid; else lo = mid;
    }
    return 0.5f * (lo + hi);
  }
};

// Samples a in [a0, a1] at step da, after a straight lead-in from above.
std::vector<glm::vec2> trochoidStroke(const Trochoid& tr, float a0, float a1, float da,
                                      int leadIn = 3) {
  std::vector<glm::vec2> pts;
  const glm::vec2 start = tr.at(a0);
  for (int k = leadIn; k > 0; --k) pts.push_back(start - glm::vec2(0.0f, 12.0f * static_cast<float>(k)));
  for (float a = a0; a <= a1 + 1e-4f; a += da) pts.push_back(tr.at(a));
  return pts;
}

} // namespace

TEST(LoopGesture, FindsCleanCircularLoop) {
  const Trochoid tr;
  const float da = 0.25f;
  const int leadIn = 3;
  const auto pts = trochoidStroke(tr, 0.0f, 2.0f * kPi + 1.5f, da, leadIn);
  const auto loops = findLoops(pts);
  ASSERT_EQ(loops.size(), 1u);
  const float aStar = tr.crossingParameter();
  const auto expectedFirst = static_cast<std::size_t>(leadIn) + static_cast<std::size_t>(std::floor(aStar / da));
  const auto expectedLast =
      static_cast<std::size_t>(leadIn) + static_cast<std::size_t>(std::floor((2.0f * kPi - aStar) / da));
  EXPECT_EQ(loops[0].firstSegment, expectedFirst);
  EXPECT_EQ(loops[0].lastSegment, expectedLast);
  const glm::vec2 expectedCrossing = tr.at(aStar);
  EXPECT_NEAR(loops[0].crossing.x, expectedCrossing.x, 1.0f);
  EXPECT_NEAR(loops[0].crossing.y, expectedCrossing.y, 1.0f);
  EXPECT_NEAR(expectedCrossing.y, tr.origin.y + tr.b * kPi, 1e-3f);
  // The parameters place the crossing on both segments.
  const Loop& l = loops[0];
  const glm::vec2 onFirst = glm::mix(pts[l.firstSegment], pts[l.firstSegment + 1], l.firstParam);
  const glm::vec2 onLast = glm::mix(pts[l.lastSegment], pts[l.lastSegment + 1], l.lastParam);
  EXPECT_LT(glm::length(onFirst - l.crossing), 1e-3f);
  EXPECT_LT(glm::length(onLast - l.crossing), 1e-3f);
}

TEST(LoopGesture, RejectsNonConvexCrossing) {
  // The loop closes, but its polygon has a deep notch: (0,0) (10,0) (10,10) (5,1) (0,10) covers
  // 55% of its hull.
  const std::vector<glm::vec2> notch = {{-5, 0}, {10, 0}, {10, 10}, {5, 1}, {0, 10}, {0, -5}};
  EXPECT_TRUE(findLoops(notch).empty());
  // The same shape without the notch is accepted.
  const std::vector<glm::vec2> square = {{-5, 0}, {10, 0}, {10, 10}, {5, 10.5f}, {0, 10}, {0, -5}};
  EXPECT_EQ(findLoops(square).size(), 1u);
}

TEST(LoopGesture, RejectsFigureEight) {
  // Segment 0 is crossed by the last segment, but the polygon between twists into an eight: its
  // two lobes have opposite signed areas. (The eight's own waist closes a 3-point loop, under
  // minPoints.)
  const std::vector<glm::vec2> eight = {{-5, 0}, {10, 0}, {0, 10}, {10, 10}, {2, 0.5f}, {3, -5}};
  EXPECT_TRUE(findLoops(eight).empty());
}

TEST(LoopGesture, StraightStrokeHasNoLoops) {
  std::vector<glm::vec2> pts;
  for (int k = 0; k < 30; ++k) pts.push_back({100.0f + 0.5f * static_cast<float>(k), 10.0f * static_cast<float>(k)});
  EXPECT_TRUE(findLoops(pts).empty());
  EXPECT_TRUE(findLoops(std::vector<glm::vec2>{}).empty());
  EXPECT_TRUE(findLoops(std::vector<glm::vec2>{{0, 0}, {1, 1}, {0, 1}}).empty());
}

TEST(LoopGesture, FindsTwoSeparateLoops) {
  const Trochoid tr;
  const auto pts = trochoidStroke(tr, 0.0f, 4.0f * kPi + 1.5f, 0.25f);
  const auto loops = findLoops(pts);
  ASSERT_EQ(loops.size(), 2u);
  EXPECT_GT(loops[1].firstSegment, loops[0].lastSegment);
  EXPECT_NEAR(loops[0].crossing.y, tr.origin.y + tr.b * kPi, 1.0f);
  EXPECT_NEAR(loops[1].crossing.y, tr.origin.y + 3.0f * tr.b * kPi, 1.0f);
}

TEST(LoopGesture, NearestCrossingSegmentWins) {
  // Segment 0 is crossed by segment 3 (closing a square loop) and later by segment 5.
  const std::vector<glm::vec2> pts = {{0, 0}, {10, 0}, {10, 3}, {8, 3}, {8, -1}, {4, -1}, {4, 2}, {4, 6}};
  const auto loops = findLoops(pts, {.minConvexity = 0.85f, .minPoints = 3});
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_EQ(loops[0].firstSegment, 0u);
  EXPECT_EQ(loops[0].lastSegment, 3u);
  EXPECT_NEAR(loops[0].crossing.x, 8.0f, 1e-5f);
  EXPECT_NEAR(loops[0].crossing.y, 0.0f, 1e-5f);
}

TEST(LoopGesture, MinPointsRejectsTinyLoops) {
  const std::vector<glm::vec2> pts = {{0, 0}, {10, 0}, {10, 3}, {8, 3}, {8, -1}};
  EXPECT_EQ(findLoops(pts, {.minConvexity = 0.85f, .minPoints = 4}).size(), 1u);
  EXPECT_TRUE(findLoops(pts, {.minConvexity = 0.85f, .minPoints = 5}).empty());
}

TEST(LoopGesture, LoopBecomesOneHelixTurn) {
  // The stroke lies in the plane z = -0.5 seen along -z: screen pixels scaled to scene units, with
  // y flipped (screen down is -y in the world).
  const Trochoid tr;
  const auto pts2 = trochoidStroke(tr, 0.0f, 2.0f * kPi + 1.5f, 0.25f);
  const auto loops = findLoops(pts2);
  ASSERT_EQ(loops.size(), 1u);
  const Loop& loop = loops[0];
  std::vector<glm::vec3> pts;
  for (glm::vec2 p : pts2) pts.push_back({p.x * 0.001f, -p.y * 0.001f, -0.5f});
  const glm::vec3 view{0.0f, 0.0f, -1.0f};
  const auto before = pts;

  // Independent expectations from the definition.
  const std::size_t i = loop.firstSegment;
  const std::size_t j = loop.lastSegment;
  glm::vec3 axis = before[j + 1] - before[i];
  axis = glm::normalize(axis - view * glm::dot(axis, view));
  glm::vec3 centroid{0.0f};
  for (std::size_t k = i + 1; k <= j; ++k) centroid += before[k];
  centroid /= static_cast<float>(j - i);
  float radius = 0.0f;
  for (std::size_t k = i + 1; k <= j; ++k) {
    const glm::vec3 q = before[k] - centroid;
    radius += glm::length(q - axis * glm::dot(q, axis));
  }
  radius /= static_cast<float>(j - i);

  const float pitchFactor = 1.2f;
  const auto helix = loopHelix(pts, loop, view, pitchFactor);
  EXPECT_NEAR(glm::dot(helix.axis, axis), 1.0f, 1e-5f);
  EXPECT_NEAR(helix.radius, radius, 1e-6f);
  EXPECT_NEAR(helix.pitch, pitchFactor * radius, 1e-6f);
  const glm::vec3 crossing3{loop.crossing.x * 0.001f, -loop.crossing.y * 0.001f, -0.5f};
  EXPECT_LT(glm::length(helix.start - crossing3), 1e-5f);
  EXPECT_LT(glm::length(helix.at(0.0f) - helix.start), 1e-6f);
  EXPECT_LT(glm::length(helix.at(1.0f) - (helix.start + helix.axis * helix.pitch)), 1e-6f);

  loopToHelix(pts, loop, view, pitchFactor);
  ASSERT_EQ(pts.size(), before.size());
  for (std::size_t k = 0; k <= i; ++k) EXPECT_EQ(pts[k], before[k]) << "point " << k;

  float previousAxial = glm::dot(helix.start - helix.axisPoint, axis);
  float turned = 0.0f;
  auto angleOf = [&](glm::vec3 p) {
    const glm::vec3 q = p - helix.axisPoint;
    return std::atan2(glm::dot(q, helix.binormal), glm::dot(q, helix.radial));
  };
  float previousAngle = angleOf(helix.start);
  for (std::size_t k = i + 1; k <= j; ++k) {
    const glm::vec3 q = pts[k] - helix.axisPoint;
    const float axial = glm::dot(q, axis);
    const float distance = glm::length(q - axis * axial);
    EXPECT_NEAR(distance, radius, 0.01f * radius) << "point " << k;
    EXPECT_GT(axial, previousAxial) << "point " << k;
    previousAxial = axial;
    float step = angleOf(pts[k]) - previousAngle;
    if (step > kPi) step -= 2.0f * kPi;
    if (step < -kPi) step += 2.0f * kPi;
    EXPECT_GT(step, 0.0f) << "point " << k;
    turned += step;
    previousAngle = angleOf(pts[k]);
  }
  // The last loop point is one step short of a full turn; the helix covers (nearly) one turn.
  const float perPoint = 2.0f * kPi / static_cast<float>(j - i + 1);
  EXPECT_NEAR(turned, 2.0f * kPi - perPoint, 1.5f * perPoint);
  EXPECT_LT(previousAxial - glm::dot(helix.start - helix.axisPoint, axis), helix.pitch);
  EXPECT_GT(previousAxial - glm::dot(helix.start - helix.axisPoint, axis), 0.7f * helix.pitch);

  // Points after the loop move by one pitch along the axis.
  for (std::size_t k = j + 1; k < pts.size(); ++k) {
    EXPECT_LT(glm::length(pts[k] - (before[k] + helix.axis * helix.pitch)), 1e-6f) << "point " << k;
  }
}

TEST(LoopGesture, HelixRejectsLoopOutsideStroke) {
  std::vector<glm::vec3> pts(5, glm::vec3(0.0f));
  EXPECT_THROW(loopToHelix(pts, Loop{0, 4, {}}, {0, 0, -1}), std::invalid_argument);
  EXPECT_THROW(loopToHelix(pts, Loop{1, 2, {}}, {0, 0, -1}), std::invalid_argument);
}
