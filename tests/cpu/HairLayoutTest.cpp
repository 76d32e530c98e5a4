#include <gtest/gtest.h>

#include "HairLayout.h"

namespace hs::compute {
namespace {

CapturedWisp straightWisp(std::size_t points) {
  CapturedWisp w;
  w.rootUV = {0.5f, 0.5f};
  for (std::size_t i = 0; i < points; ++i) w.points.push_back({{0.0f, -0.01f * static_cast<float>(i), 0.0f}, 0.001f, 0.0f});
  return w;
}

TEST(HairLayout, OffsetsAndCountsAddUp) {
  const CapturedWisp a = straightWisp(5), b = straightWisp(3);
  const WispInput inputs[] = {{&a, {7}}, {&b, {2}}};
  FormationSettings settings;
  settings.samplesPerSegment = 3;
  const HairLayout layout = buildHairLayout(inputs, settings);
  ASSERT_EQ(layout.strandCount(), 9u);
  EXPECT_EQ(layout.wisps[1].firstStrand, 7u);
  EXPECT_EQ(layout.strandPointCount, 7u * 5 + 2u * 3);
  EXPECT_EQ(layout.renderPointCount, 7u * 13 + 2u * 7);
  EXPECT_EQ(layout.maxRenderPointsPerStrand, 13u);
  EXPECT_EQ(layout.strands[8].firstPoint, 7u * 5 + 3u);
  EXPECT_EQ(layout.strands[0].thicknessScale, 1.0f) << "the skeleton keeps the nominal width";
}

TEST(HairLayout, RefusesAbsurdCountsNamingTheWisp) {
  const CapturedWisp a = straightWisp(5), one = straightWisp(1);
  for (std::uint32_t bad : {0u, 1000000000u}) {
    const WispInput inputs[] = {{&a, {10}}, {&a, {bad}}};
    try {
      buildHairLayout(inputs, {});
      FAIL() << bad;
    } catch (const LayoutError& e) {
      EXPECT_NE(std::string(e.what()).find("wisps[1]"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(std::to_string(bad)), std::string::npos) << e.what();
    }
  }
  const WispInput tooShort[] = {{&one, {10}}};
  EXPECT_THROW(buildHairLayout(tooShort, {}), LayoutError);
  const CapturedWisp tooLong = straightWisp(gpu::kMaxControlPoints + 1);
  const WispInput longInputs[] = {{&tooLong, {10}}};
  EXPECT_THROW(buildHairLayout(longInputs, {}), LayoutError);
}

TEST(HairLayout, NoWispsIsABareHead) {
  const HairLayout empty = buildHairLayout({}, {});
  EXPECT_EQ(empty.wispCount(), 0u);
  EXPECT_EQ(empty.strandCount(), 0u);
  EXPECT_EQ(empty.renderPointCount, 0u);
  EXPECT_TRUE(empty.controlPoints.empty());
}

} // namespace
} // namespace hs::compute
