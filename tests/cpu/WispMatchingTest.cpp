// Wisp matching (§4.2.1): closest roots in (u,v), one to one, whatever order the keys store wisps in.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "WispMatching.h"

using hs::compute::matchWisps;
using hs::compute::WispPair;

namespace {

// Roots of a small hairstyle in patch (u,v): u from the left ear (0) to the right ear (1), v from
// the forehead (0) to the nape (1).
const std::vector<glm::vec2> kStyle = {
    {0.92f, 0.50f}, // 0: above the right ear
    {0.08f, 0.50f}, // 1: above the left ear
    {0.50f, 0.20f}, // 2: crown, front
    {0.50f, 0.85f}, // 3: nape
    {0.70f, 0.35f}, // 4: right temple
    {0.30f, 0.35f}, // 5: left temple
};

// The partner of wisp a in key A, or nullopt.
std::optional<std::uint32_t> partnerOf(const std::vector<WispPair>& pairs, std::uint32_t a) {
  for (const WispPair& p : pairs) {
    if (p.a == a) return p.b;
  }
  ADD_FAILURE() << "wisp " << a << " of key A is missing from the result";
  return std::nullopt;
}

std::size_t countOnlyA(const std::vector<WispPair>& pairs) {
  std::size_t n = 0;
  for (const WispPair& p : pairs) n += (p.a && !p.b) ? 1u : 0u;
  return n;
}

std::size_t countOnlyB(const std::vector<WispPair>& pairs) {
  std::size_t n = 0;
  for (const WispPair& p : pairs) n += (!p.a && p.b) ? 1u : 0u;
  return n;
}

} // namespace

TEST(WispMatching, RightEarPairsWithRightEarAfterTheKeyIsShuffled) {
  // Key B: the same style, each root moved a little, stored in another order.
  const std::vector<std::uint32_t> order = {3, 5, 0, 2, 1, 4}; // B[i] is style wisp order[i]
  const std::vector<glm::vec2> nudge = {{0.01f, -0.02f}, {-0.015f, 0.01f}, {0.02f, 0.0f},
                                        {0.0f, 0.02f},   {-0.01f, -0.01f}, {0.012f, 0.015f}};
  std::vector<glm::vec2> keyB;
  for (std::size_t i = 0; i < order.size(); ++i) keyB.push_back(kStyle[order[i]] + nudge[i]);

  const std::vector<WispPair> pairs = matchWisps(kStyle, keyB);
  ASSERT_EQ(pairs.size(), kStyle.size());
  for (std::uint32_t a = 0; a < kStyle.size(); ++a) {
    const auto b = partnerOf(pairs, a);
    ASSERT_TRUE(b.has_value()) << "wisp " << a << " left unpaired";
    EXPECT_EQ(order[*b], a) << "wisp " << a << " of key A went to B[" << *b << "], style wisp " << order[*b];
  }
  // The wisp above the right ear in particular.
  EXPECT_EQ(partnerOf(pairs, 0), 2u);
  EXPECT_EQ(countOnlyA(pairs), 0u);
  EXPECT_EQ(countOnlyB(pairs), 0u);
}

TEST(WispMatching, ResultListsEveryAWispInOrderThenTheNewBWisps) {
  const std::vector<glm::vec2> keyA = {kStyle[0], kStyle[1]};
  const std::vector<glm::vec2> keyB = {kStyle[3], kStyle[1], kStyle[2], kStyle[0]};
  const std::vector<WispPair> pairs = matchWisps(keyA, keyB);
  ASSERT_EQ(pairs.size(), 4u);
  EXPECT_EQ(pairs[0].a, 0u);
  EXPECT_EQ(pairs[0].b, 3u);
  EXPECT_EQ(pairs[1].a, 1u);
  EXPECT_EQ(pairs[1].b, 1u);
  EXPECT_FALSE(pairs[2].a.has_value());
  EXPECT_EQ(pairs[2].b, 0u);
  EXPECT_FALSE(pairs[3].a.has_value());
  EXPECT_EQ(pairs[3].b, 2u);
}

TEST(WispMatching, MoreWispsInTheNextKeyGrowOutOfTheirRoots) {
  // Key B adds the nape and crown wisps: they are b-only, every A wisp keeps its own partner.
  const std::vector<glm::vec2> keyA = {kStyle[0], kStyle[1], kStyle[4]};
  const std::vector<glm::vec2> keyB = kStyle;
  const std::vector<WispPair> pairs = matchWisps(keyA, keyB);
  EXPECT_EQ(partnerOf(pairs, 0), 0u);
  EXPECT_EQ(partnerOf(pairs, 1), 1u);
  EXPECT_EQ(partnerOf(pairs, 2), 4u);
  EXPECT_EQ(countOnlyA(pairs), 0u);
  ASSERT_EQ(countOnlyB(pairs), 3u);
  std::vector<std::uint32_t> grown;
  for (const WispPair& p : pairs) {
    if (!p.a) grown.push_back(*p.b);
  }
  EXPECT_EQ(grown, (std::vector<std::uint32_t>{2, 3, 5}));
}

TEST(WispMatching, FewerWispsInTheNextKeyShrinkIntoTheirRoots) {
  const std::vector<glm::vec2> keyA = kStyle;
  const std::vector<glm::vec2> keyB = {kStyle[5], kStyle[0]};
  const std::vector<WispPair> pairs = matchWisps(keyA, keyB);
  ASSERT_EQ(pairs.size(), kStyle.size());
  EXPECT_EQ(partnerOf(pairs, 0), 1u);
  EXPECT_EQ(partnerOf(pairs, 5), 0u);
  for (std::uint32_t a : {1u, 2u, 3u, 4u}) EXPECT_FALSE(partnerOf(pairs, a).has_value()) << "wisp " << a;
  EXPECT_EQ(countOnlyA(pairs), 4u);
  EXPECT_EQ(countOnlyB(pairs), 0u);
}

TEST(WispMatching, IsOneToOneTakingTheGloballyClosestPairFirst) {
  // A0's nearest is B0, but A1 is closer still to B0: A1-B0 is paired first, A0 gets B1.
  const std::vector<glm::vec2> keyA = {{0.0f, 0.5f}, {0.3f, 0.5f}};
  const std::vector<glm::vec2> keyB = {{0.25f, 0.5f}, {1.0f, 0.5f}};
  const std::vector<WispPair> pairs = matchWisps(keyA, keyB);
  EXPECT_EQ(partnerOf(pairs, 1), 0u);
  EXPECT_EQ(partnerOf(pairs, 0), 1u);
}

TEST(WispMatching, TiesGoToTheLowerIndices) {
  // Distances are exact in binary: 0.25 either way.
  {
    const std::vector<glm::vec2> keyA = {{0.5f, 0.5f}};
    const std::vector<glm::vec2> keyB = {{0.75f, 0.5f}, {0.25f, 0.5f}};
    const std::vector<WispPair> pairs = matchWisps(keyA, keyB);
    EXPECT_EQ(partnerOf(pairs, 0), 0u);
    ASSERT_EQ(pairs.size(), 2u);
    EXPECT_EQ(pairs[1].b, 1u);
  }
  {
    const std::vector<glm::vec2> keyA = {{0.75f, 0.5f}, {0.25f, 0.5f}};
    const std::vector<glm::vec2> keyB = {{0.5f, 0.5f}};
    const std::vector<WispPair> pairs = matchWisps(keyA, keyB);
    EXPECT_EQ(partnerOf(pairs, 0), 0u);
    EXPECT_FALSE(partnerOf(pairs, 1).has_value());
  }
  {
    // A square of four equal distances: a0-b0 first, then a1-b1.
    const std::vector<glm::vec2> keyA = {{0.25f, 0.25f}, {0.75f, 0.75f}};
    const std::vector<glm::vec2> keyB = {{0.25f, 0.75f}, {0.75f, 0.25f}};
    const std::vector<WispPair> first = matchWisps(keyA, keyB);
    EXPECT_EQ(partnerOf(first, 0), 0u);
    EXPECT_EQ(partnerOf(first, 1), 1u);
    for (int run = 0; run < 5; ++run) {
      const std::vector<WispPair> again = matchWisps(keyA, keyB);
      ASSERT_EQ(again.size(), first.size());
      for (std::size_t i = 0; i < first.size(); ++i) {
        EXPECT_EQ(again[i].a, first[i].a);
        EXPECT_EQ(again[i].b, first[i].b);
      }
    }
  }
}

TEST(WispMatching, EmptySides) {
  const std::vector<glm::vec2> none;
  EXPECT_TRUE(matchWisps(none, none).empty());

  const std::vector<WispPair> grown = matchWisps(none, kStyle);
  ASSERT_EQ(grown.size(), kStyle.size());
  for (std::uint32_t i = 0; i < grown.size(); ++i) {
    EXPECT_FALSE(grown[i].a.has_value());
    EXPECT_EQ(grown[i].b, i);
  }

  const std::vector<WispPair> shrunk = matchWisps(kStyle, none);
  ASSERT_EQ(shrunk.size(), kStyle.size());
  for (std::uint32_t i = 0; i < shrunk.size(); ++i) {
    EXPECT_EQ(shrunk[i].a, i);
    EXPECT_FALSE(shrunk[i].b.has_value());
  }
}

TEST(WispMatching, MaxDistanceLeavesFarWispsUnpaired) {
  const std::vector<glm::vec2> keyA = {{0.1f, 0.5f}, {0.9f, 0.5f}};
  const std::vector<glm::vec2> keyB = {{0.15f, 0.5f}, {0.2f, 0.9f}};
  const std::vector<WispPair> pairs = matchWisps(keyA, keyB, 0.1f);
  EXPECT_EQ(partnerOf(pairs, 0), 0u);
  EXPECT_FALSE(partnerOf(pairs, 1).has_value()); // the right-ear wisp shrinks rather than cross the head
  EXPECT_EQ(countOnlyB(pairs), 1u);
  // Without a limit it pairs across the head.
  EXPECT_EQ(partnerOf(matchWisps(keyA, keyB), 1), 1u);
}

TEST(WispMatching, RejectsBadInput) {
  const std::vector<glm::vec2> bad = {{0.5f, 0.5f}, {std::numeric_limits<float>::quiet_NaN(), 0.5f}};
  EXPECT_THROW(matchWisps(bad, kStyle), std::invalid_argument);
  EXPECT_THROW(matchWisps(kStyle, bad), std::invalid_argument);
  EXPECT_THROW(matchWisps(kStyle, kStyle, -1.0f), std::invalid_argument);
  EXPECT_THROW(matchWisps(kStyle, kStyle, std::numeric_limits<float>::quiet_NaN()), std::invalid_argument);
  try {
    matchWisps(kStyle, bad);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("key B wisp 1"), std::string::npos) << e.what();
  }
}
