// Physical/detail decomposition (§4.1.1, Fig. 6).
#include <cmath>

#include <gtest/gtest.h>

#include "Head.h"
#include "StrandDecomposition.h"

namespace hs::compute {
namespace {

using glm::vec3;

std::vector<CapturedPoint> strand(int n, const std::function<vec3(float)>& shape) {
  std::vector<CapturedPoint> points;
  for (int i = 0; i < n; ++i) points.push_back({shape(static_cast<float>(i) / static_cast<float>(n - 1)), 0.001f, 0.0f});
  return points;
}

float distanceToLine(vec3 p, vec3 a, vec3 b) {
  const vec3 u = glm::normalize(b - a);
  const vec3 d = p - a;
  return glm::length(d - glm::dot(d, u) * u);
}

TEST(StrandDecomposition, StraightStrokeHasNoDetail) {
  const auto points = strand(12, [](float t) { return vec3(0.02f * t, -0.3f * t, 0.01f * t); });
  const Decomposition d = decomposeStrand(points, vec3(0, 1, 0), nullptr);
  for (std::size_t j = 0; j < points.size(); ++j) {
    EXPECT_LT(glm::length(vec3(d.rest[j].detail)), 1e-6f) << j;
    EXPECT_LT(glm::length(d.masses[j] - points[j].position), 1e-6f) << j;
  }
}

TEST(StrandDecomposition, SineStrokePutsMassesOnTheAxisAndDetailsAcrossIt) {
  const auto points = strand(25, [](float t) { return vec3(0.03f * std::sin(12.0f * t), -0.3f * t, 0.0f); });
  const Decomposition d = decomposeStrand(points, vec3(0, 0, 1), nullptr);
  const vec3 a = points.front().position, b = points.back().position;
  const vec3 axis = glm::normalize(b - a);
  float largest = 0.0f;
  for (std::size_t j = 0; j < points.size(); ++j) {
    EXPECT_LT(distanceToLine(d.masses[j], a, b), 1e-6f) << "mass " << j << " is off the regression axis";
    const vec3 detail = points[j].position - d.masses[j];
    EXPECT_LT(std::abs(glm::dot(detail, axis)), 1e-6f) << "detail " << j << " is not perpendicular to the axis";
    largest = std::max(largest, glm::length(detail));
  }
  EXPECT_GT(largest, 0.02f);
  EXPECT_EQ(d.axisPieces, 1u);
}

TEST(StrandDecomposition, RestReconstructionGivesBackTheControlPoints) {
  const auto points = strand(30, [](float t) {
    return vec3(0.02f * std::cos(20.0f * t), -0.25f * t, 0.02f * std::sin(20.0f * t)); // a helix: a curl
  });
  const Decomposition d = decomposeStrand(points, vec3(0, 1, 0), nullptr);
  const auto rebuilt = reconstructControlPoints(d.masses, d.rest, d.rootFrame);
  for (std::size_t j = 0; j < points.size(); ++j)
    EXPECT_LT(glm::length(rebuilt[j] - points[j].position), 1e-6f) << j;
}

TEST(StrandDecomposition, BackwardProjectionsKeepMassesInOrder) {
  // A loop that runs back up the strand: raw projections go backward.
  const auto points = strand(20, [](float t) {
    const float a = 6.2831853f * t;
    return vec3(0.03f * std::sin(a), -0.1f * t + 0.04f * std::sin(a) * (t < 0.5f ? 1.0f : -1.0f), 0.0f);
  });
  const Decomposition d = decomposeStrand(points, vec3(0, 0, 1), nullptr);
  const vec3 axis = glm::normalize(points.back().position - points.front().position);
  for (std::size_t j = 1; j < points.size(); ++j) {
    const float step = glm::dot(d.masses[j] - d.masses[j - 1], axis);
    EXPECT_GT(step, 0.0f) << "mass " << j << " is not after mass " << j - 1;
    EXPECT_GT(d.rest[j].target.w, 0.0f);
  }
  const auto rebuilt = reconstructControlPoints(d.masses, d.rest, d.rootFrame);
  for (std::size_t j = 0; j < points.size(); ++j) EXPECT_LT(glm::length(rebuilt[j] - points[j].position), 1e-6f);
}

TEST(StrandDecomposition, AnAxisThroughTheHeadIsSplitSoNoMassStartsInside) {
  const auto head = makeProceduralHead();
  const SkullFrame& skull = head->skull();
  // Hair combed from the forehead over the crown to the nape, following the skull 8 mm out.
  const auto points = strand(24, [&](float t) {
    const float angle = -1.2f + 2.9f * t; // from the front, over the top, to the back
    const vec3 dir(0.0f, std::cos(angle), std::sin(angle));
    const vec3 p = skull.center + skull.radius * dir;
    return head->pushOutside(p + 0.02f * dir, 0.008f);
  });
  const Decomposition d = decomposeStrand(points, vec3(0, 0, 1), head.get());
  EXPECT_GT(d.axisPieces, 1u);
  for (std::size_t j = 0; j < points.size(); ++j)
    EXPECT_GE(head->signedDistance(d.masses[j]), 0.0f) << "mass " << j << " starts inside the head";
  const auto rebuilt = reconstructControlPoints(d.masses, d.rest, d.rootFrame);
  for (std::size_t j = 0; j < points.size(); ++j) EXPECT_LT(glm::length(rebuilt[j] - points[j].position), 1e-6f);
}

TEST(StrandDecomposition, RefusesTooFewOrNonFinitePoints) {
  EXPECT_THROW(decomposeStrand(strand(1, [](float) { return vec3(0); }), vec3(0, 1, 0), nullptr), std::invalid_argument);
  auto points = strand(5, [](float t) { return vec3(0, -t, 0); });
  points[2].position.y = std::nanf("");
  EXPECT_THROW(decomposeStrand(points, vec3(0, 1, 0), nullptr), std::invalid_argument);
}

} // namespace
} // namespace hs::compute
