// Mass sampling (§4.2.2, Fig. 8): the shorter strand gains nodes on its own segments, from the root
// round after round, without changing shape.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "MassSampling.h"

using hs::compute::CapturedPoint;
using hs::compute::insertionsPerSegment;
using hs::compute::resampleStrand;
using hs::compute::resampleWisp;

namespace {

// The paper's traversal as written: root to tip, one node per segment, until the counts match.
std::vector<std::uint32_t> traverseRounds(std::uint32_t shortNodes, std::uint32_t longNodes) {
  std::vector<std::uint32_t> added(shortNodes - 1, 0);
  std::uint32_t nodes = shortNodes;
  while (nodes < longNodes) {
    for (std::size_t j = 0; j < added.size() && nodes < longNodes; ++j) {
      ++added[j];
      ++nodes;
    }
  }
  return added;
}

// A bent 3D strand: not straight, not planar, uneven segment lengths.
std::vector<glm::vec3> bentStrand(std::uint32_t n) {
  std::vector<glm::vec3> nodes;
  for (std::uint32_t i = 0; i < n; ++i) {
    const float s = static_cast<float>(i);
    nodes.push_back({0.02f * std::sin(s), -0.03f * s - 0.004f * s * s, 0.01f * std::cos(1.7f * s)});
  }
  return nodes;
}

float distanceToSegment(glm::vec3 p, glm::vec3 a, glm::vec3 b) {
  const glm::vec3 ab = b - a;
  const float t = glm::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0f, 1.0f);
  return glm::length(p - (a + t * ab));
}

} // namespace

TEST(MassSampling, PaperExampleSixToTwelve) {
  EXPECT_EQ(insertionsPerSegment(6, 12), (std::vector<std::uint32_t>{2, 1, 1, 1, 1}));
}

TEST(MassSampling, TwoToSevenPutsEverythingOnTheOnlySegment) {
  EXPECT_EQ(insertionsPerSegment(2, 7), (std::vector<std::uint32_t>{5}));
  const std::vector<glm::vec3> strand = {{0.0f, 0.0f, 0.0f}, {0.0f, -0.6f, 0.0f}};
  const std::vector<glm::vec3> out = resampleStrand(strand, 7);
  ASSERT_EQ(out.size(), 7u);
  for (std::size_t i = 0; i < out.size(); ++i) {
    EXPECT_NEAR(out[i].y, -0.1f * static_cast<float>(i), 1e-6f) << "node " << i;
    EXPECT_EQ(out[i].x, 0.0f);
    EXPECT_EQ(out[i].z, 0.0f);
  }
}

TEST(MassSampling, ClosedFormMatchesTheRoundByRoundTraversal) {
  for (std::uint32_t s = 2; s <= 30; ++s) {
    for (std::uint32_t l = s; l <= 80; ++l) {
      ASSERT_EQ(insertionsPerSegment(s, l), traverseRounds(s, l)) << s << " -> " << l;
    }
  }
  EXPECT_EQ(insertionsPerSegment(17, 25), traverseRounds(17, 25)); // the paper's other example
}

TEST(MassSampling, EqualCountsInsertNothingAndReturnTheStrandBitForBit) {
  EXPECT_EQ(insertionsPerSegment(9, 9), std::vector<std::uint32_t>(8, 0));
  const std::vector<glm::vec3> strand = bentStrand(9);
  const std::vector<glm::vec3> out = resampleStrand(strand, 9);
  ASSERT_EQ(out.size(), strand.size());
  EXPECT_EQ(std::memcmp(out.data(), strand.data(), strand.size() * sizeof(glm::vec3)), 0);

  std::vector<CapturedPoint> wisp(4);
  for (std::size_t i = 0; i < wisp.size(); ++i) {
    wisp[i] = {strand[i], 0.1f * static_cast<float>(i), 0.3f};
  }
  const std::vector<CapturedPoint> same = resampleWisp(wisp, 4);
  ASSERT_EQ(same.size(), 4u);
  for (std::size_t i = 0; i < wisp.size(); ++i) {
    EXPECT_EQ(std::memcmp(&same[i], &wisp[i], sizeof(CapturedPoint)), 0) << "point " << i;
  }
}

TEST(MassSampling, SingleNodeHasNoSegmentsAndRepeatsItsPosition) {
  EXPECT_TRUE(insertionsPerSegment(1, 1).empty());
  EXPECT_TRUE(insertionsPerSegment(1, 8).empty());
  const std::vector<glm::vec3> root = {{0.1f, 0.2f, 0.3f}};
  const std::vector<glm::vec3> out = resampleStrand(root, 8);
  ASSERT_EQ(out.size(), 8u);
  for (const glm::vec3& p : out) EXPECT_EQ(p, root[0]);

  const std::vector<CapturedPoint> one = {{root[0], 0.4f, 0.2f}};
  const std::vector<CapturedPoint> grown = resampleWisp(one, 5);
  ASSERT_EQ(grown.size(), 5u);
  for (const CapturedPoint& p : grown) {
    EXPECT_EQ(p.position, root[0]);
    EXPECT_EQ(p.closeness, 0.4f);
    EXPECT_EQ(p.fuzziness, 0.2f);
  }
}

TEST(MassSampling, RejectsImpossibleCounts) {
  EXPECT_THROW(insertionsPerSegment(7, 6), std::invalid_argument);
  EXPECT_THROW(insertionsPerSegment(0, 6), std::invalid_argument);
  const std::vector<glm::vec3> strand = bentStrand(6);
  EXPECT_THROW(resampleStrand(strand, 5), std::invalid_argument);
  EXPECT_THROW(resampleStrand(std::vector<glm::vec3>{}, 5), std::invalid_argument);
  EXPECT_THROW(resampleWisp(std::vector<CapturedPoint>{}, 5), std::invalid_argument);
}

TEST(MassSampling, KeepsEveryOriginalNodeAndPlacesNewOnesEvenlyOnTheOldSegments) {
  for (const auto& [shortNodes, longNodes] : {std::pair{6u, 12u}, std::pair{17u, 25u}, std::pair{3u, 14u},
                                             std::pair{5u, 6u}, std::pair{10u, 40u}}) {
    const std::vector<glm::vec3> strand = bentStrand(shortNodes);
    const std::vector<glm::vec3> out = resampleStrand(strand, longNodes);
    ASSERT_EQ(out.size(), longNodes) << shortNodes << " -> " << longNodes;
    const std::vector<std::uint32_t> insertions = insertionsPerSegment(shortNodes, longNodes);

    std::size_t index = 0;
    for (std::uint32_t j = 0; j + 1 < shortNodes; ++j) {
      // The original node, bit for bit.
      EXPECT_EQ(out[index], strand[j]) << shortNodes << " -> " << longNodes << ", original node " << j;
      const glm::vec3 a = strand[j];
      const glm::vec3 b = strand[j + 1];
      const float step = glm::length(b - a) / static_cast<float>(insertions[j] + 1);
      for (std::uint32_t k = 0; k <= insertions[j]; ++k) {
        const glm::vec3 p = out[index + k];
        const glm::vec3 q = out[index + k + 1];
        EXPECT_LT(distanceToSegment(p, a, b), 1e-6f) << "segment " << j << " node " << k;
        EXPECT_NEAR(glm::length(q - p), step, 1e-6f) << "segment " << j << " spacing " << k;
      }
      index += insertions[j] + 1;
    }
    EXPECT_EQ(index, longNodes - 1u);
    EXPECT_EQ(out.back(), strand.back());

    // The shape (total length) is unchanged.
    float before = 0.0f;
    float after = 0.0f;
    for (std::size_t i = 0; i + 1 < strand.size(); ++i) before += glm::length(strand[i + 1] - strand[i]);
    for (std::size_t i = 0; i + 1 < out.size(); ++i) after += glm::length(out[i + 1] - out[i]);
    EXPECT_NEAR(after, before, 1e-5f);
  }
}

TEST(MassSampling, TotalCountIsTheTarget) {
  for (std::uint32_t s = 1; s <= 12; ++s) {
    for (std::uint32_t l = s; l <= 48; ++l) {
      std::uint32_t total = s;
      for (std::uint32_t k : insertionsPerSegment(s, l)) total += k;
      if (s > 1) {
        EXPECT_EQ(total, l) << s << " -> " << l;
      }
      EXPECT_EQ(resampleStrand(bentStrand(s), l).size(), l) << s << " -> " << l;
    }
  }
}

TEST(MassSampling, WispStyleIsInterpolatedLikeThePosition) {
  const std::vector<CapturedPoint> wisp = {
      {{0.0f, 0.0f, 0.0f}, 0.2f, 0.0f},
      {{0.0f, -0.3f, 0.0f}, 0.5f, 0.6f},
      {{0.1f, -0.3f, 0.0f}, 0.5f, 0.0f},
  };
  const std::vector<CapturedPoint> out = resampleWisp(wisp, 6); // 2 segments, 3 extra: 2, 1
  ASSERT_EQ(out.size(), 6u);
  // Segment 0 at thirds, segment 1 at its middle.
  EXPECT_NEAR(out[1].position.y, -0.1f, 1e-6f);
  EXPECT_NEAR(out[1].closeness, 0.3f, 1e-6f);
  EXPECT_NEAR(out[1].fuzziness, 0.2f, 1e-6f);
  EXPECT_NEAR(out[2].position.y, -0.2f, 1e-6f);
  EXPECT_NEAR(out[2].closeness, 0.4f, 1e-6f);
  EXPECT_NEAR(out[2].fuzziness, 0.4f, 1e-6f);
  EXPECT_EQ(out[3].position, wisp[1].position);
  EXPECT_EQ(out[3].fuzziness, 0.6f);
  EXPECT_NEAR(out[4].position.x, 0.05f, 1e-6f);
  EXPECT_NEAR(out[4].closeness, 0.5f, 1e-6f);
  EXPECT_NEAR(out[4].fuzziness, 0.3f, 1e-6f);
  EXPECT_EQ(out[5].position, wisp[2].position);
}
