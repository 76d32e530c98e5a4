// The strand level-of-detail order: the skeleton first, every level's strands a prefix of each
// wisp's order (so a higher level only adds strands), and every prefix spread over the whole
// spiral instead of filling it from the centre.
#include <algorithm>
#include <set>

#include <gtest/gtest.h>

#include "HairLayout.h"
#include "StrandLevels.h"

namespace hs::compute {
namespace {

CapturedWisp straightWisp() {
  CapturedWisp w;
  w.rootUV = {0.5f, 0.5f};
  for (int i = 0; i < 4; ++i) w.points.push_back({{0.0f, -0.01f * static_cast<float>(i), 0.0f}, 0.001f, 0.0f});
  return w;
}

HairLayout layoutOf(std::initializer_list<std::uint32_t> strandCounts) {
  static const CapturedWisp wisp = straightWisp();
  std::vector<WispInput> inputs;
  for (std::uint32_t n : strandCounts) inputs.push_back({&wisp, {n}});
  return buildHairLayout(inputs, {});
}

TEST(StrandLevels, EveryLevelDrawsAPrefixOfEachWispsOrder) {
  const HairLayout layout = layoutOf({1, 2, 7, 100, 333});
  const StrandLevels levels = strandLevels(layout);
  ASSERT_EQ(levels.order.size(), layout.strandCount());
  std::set<std::uint32_t> previous;
  for (float level : {0.001f, 0.01f, 0.1f, 0.25f, 0.3333f, 0.5f, 0.77f, 0.999f, 1.0f}) {
    SCOPED_TRACE(level);
    const std::uint32_t drawn = levels.drawnAt(level);
    const std::set<std::uint32_t> set(levels.order.begin(), levels.order.begin() + drawn);
    // A higher level only adds strands.
    EXPECT_TRUE(std::includes(set.begin(), set.end(), previous.begin(), previous.end()));
    std::uint32_t sum = 0;
    for (const gpu::WispGpu& w : layout.wisps) {
      const std::uint32_t inWisp = drawnInWisp(w.strandCount, level);
      sum += inWisp;
      EXPECT_GE(inWisp, 1u) << "every wisp keeps its skeleton";
      EXPECT_TRUE(set.count(w.firstStrand)) << "the skeleton is drawn first";
      // Exactly the strands of ranks 0 .. inWisp-1 of this wisp.
      for (std::uint32_t s = w.firstStrand; s < w.firstStrand + w.strandCount; ++s)
        EXPECT_EQ(set.count(s) == 1, levels.rank[s] < inWisp) << "strand " << s;
    }
    EXPECT_EQ(sum, drawn);
    previous = set;
  }
  EXPECT_EQ(levels.drawnAt(1.0f), layout.strandCount());
}

TEST(StrandLevels, EveryPrefixSpreadsOverTheWholeSpiral) {
  const HairLayout layout = layoutOf({100});
  const StrandLevels levels = strandLevels(layout);
  // Each wisp's ranks are a permutation, the skeleton's 0.
  std::vector<std::uint32_t> ranks(levels.rank.begin(), levels.rank.end());
  std::sort(ranks.begin(), ranks.end());
  for (std::uint32_t r = 0; r < ranks.size(); ++r) ASSERT_EQ(ranks[r], r);
  EXPECT_EQ(levels.rank[0], 0u);
  // The first eighth of the order holds imitators from every eighth of the spiral (imitator index,
  // which grows with the distance from the skeleton), not the innermost ones only.
  const std::uint32_t prefix = levels.drawnAt(0.125f);
  std::set<std::uint32_t> eighths;
  for (std::uint32_t i = 1; i < prefix; ++i) eighths.insert((layout.strands[levels.order[i]].imitatorIndex - 1) * 8 / 99);
  EXPECT_GE(eighths.size(), 7u) << prefix << " strands";
}

TEST(StrandLevels, FractionsOfTheStrandCount) {
  EXPECT_EQ(levelFraction(500, 1000), 0.5f);
  EXPECT_EQ(levelFraction(2000, 1000), 1.0f);
  EXPECT_EQ(levelFraction(5, 0), 1.0f);
  EXPECT_GT(levelFraction(0, 1000), 0.0f);
}

} // namespace
} // namespace hs::compute
