// StyleMapping: pen pressure and tilt curves (§3.3) are total and monotone.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "StyleMapping.h"

using hs::compute::StyleCurve;
using hs::compute::StyleMapping;

TEST(StyleMapping, LinearCurveMapsRange) {
  const StyleCurve c{0.0f, 1.0f, 2.0f, 4.0f, 1.0f};
  EXPECT_FLOAT_EQ(c(0.0f), 2.0f);
  EXPECT_FLOAT_EQ(c(0.5f), 3.0f);
  EXPECT_FLOAT_EQ(c(1.0f), 4.0f);
}

TEST(StyleMapping, ClampsOutsideInputRange) {
  const StyleCurve c{5.0f, 60.0f, 0.0f, 1.0f, 1.0f};
  EXPECT_EQ(c(-10.0f), 0.0f);
  EXPECT_EQ(c(0.0f), 0.0f);
  EXPECT_EQ(c(90.0f), 1.0f);
  EXPECT_EQ(c(std::numeric_limits<float>::infinity()), 1.0f);
  EXPECT_EQ(c(-std::numeric_limits<float>::infinity()), 0.0f);
}

TEST(StyleMapping, GammaShapesCurve) {
  const StyleCurve c{0.0f, 1.0f, 0.0f, 1.0f, 2.0f};
  EXPECT_FLOAT_EQ(c(0.5f), 0.25f);
  const StyleCurve root{0.0f, 1.0f, 0.0f, 1.0f, 0.5f};
  EXPECT_FLOAT_EQ(root(0.25f), 0.5f);
}

TEST(StyleMapping, NaNInputCountsAsInputMin) {
  const StyleCurve c{0.2f, 0.8f, 1.0f, 3.0f, 1.0f};
  EXPECT_EQ(c(std::nanf("")), c(0.2f));
  EXPECT_EQ(c(std::nanf("")), 1.0f);
}

TEST(StyleMapping, ZeroWidthInputRangeIsAStep) {
  const StyleCurve c{0.5f, 0.5f, 1.0f, 2.0f, 1.0f};
  EXPECT_EQ(c(0.4f), 1.0f);
  EXPECT_EQ(c(0.5f), 1.0f);
  EXPECT_EQ(c(0.6f), 2.0f);
  EXPECT_TRUE(std::isfinite(c(std::nanf(""))));
}

TEST(StyleMapping, DescendingOutputAndDefaultsAreMonotone) {
  const StyleCurve falling{0.0f, 1.0f, 1.0f, 0.0f, 1.0f};
  EXPECT_FLOAT_EQ(falling(0.25f), 0.75f);

  const StyleMapping style;
  float previous = -1.0f;
  for (int k = 0; k <= 20; ++k) {
    const float closeness = style.pressureToCloseness(static_cast<float>(k) / 20.0f);
    EXPECT_GT(closeness, previous);
    previous = closeness;
  }
  EXPECT_FLOAT_EQ(style.pressureToCloseness(0.0f), 0.0004f);
  EXPECT_FLOAT_EQ(style.pressureToCloseness(1.0f), 0.0016f);
  EXPECT_EQ(style.tiltToFuzziness(0.0f), 0.0f);
  EXPECT_EQ(style.tiltToFuzziness(60.0f), 1.0f);
}
