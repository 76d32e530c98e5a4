// Slow-in/slow-out and the direction check (§4.2.4), including why Eqs. 5-6 are not implemented
// as printed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include <glm/glm.hpp>

#include "KeyFrameEasing.h"

using hs::compute::directionReverses;
using hs::compute::easedFraction;
using hs::compute::easedFractions;
using hs::compute::easedSpeed;

namespace {

struct Ends {
  bool start;
  bool end;
};
constexpr Ends kAllEnds[] = {{false, false}, {true, false}, {false, true}, {true, true}};

// Eqs. 5-6 exactly as printed: s_i = floor(n_f / (n_ib + 1)) - n_f / (n_ib + 1) and
// speed_new = speed_old * (2 - |s_i|), for the frame that starts at n_f frames so far.
double printedSpeedFactor(int framesSoFar, int inBetweens) {
  const double ratio = static_cast<double>(framesSoFar) / static_cast<double>(inBetweens + 1);
  const double s = std::floor(ratio) - ratio;
  return 2.0 - std::abs(s);
}

// Fraction of the path covered at frame f of a transition with inBetweens in-between frames.
float fractionAtFrame(int frame, int inBetweens, bool easeStart, bool easeEnd) {
  return easedFraction(static_cast<float>(frame) / static_cast<float>(inBetweens + 1), easeStart, easeEnd);
}

} // namespace

TEST(KeyFrameEasing, PrintedEquationsFiveAndSixDoNotGiveTheDescribedProfile) {
  for (const int inBetweens : {9, 29}) {
    const int steps = inBetweens + 1;
    const double linearStep = 1.0 / steps; // speed_old: the linear path's distance per frame
    double covered = 0.0;
    double lowest = 10.0;
    double highest = 0.0;
    int highestAt = -1;
    std::vector<double> factors;
    for (int f = 0; f < steps; ++f) { // every frame of the transition, within one key interval
      const double factor = printedSpeedFactor(f, inBetweens);
      // s_i lies in (-1, 0]: the factor in (1, 2].
      EXPECT_GT(factor, 1.0) << "n_ib " << inBetweens << " frame " << f;
      EXPECT_LE(factor, 2.0) << "n_ib " << inBetweens << " frame " << f;
      factors.push_back(factor);
      covered += linearStep * factor;
      if (factor < lowest) lowest = factor;
      if (factor > highest) {
        highest = factor;
        highestAt = f;
      }
    }
    // The text: near 0 at both ends, 2x at the middle, landing on the key. The equations: never
    // below 1x, the peak (2x) at the very first frame, and 50 % past the next key.
    EXPECT_GT(lowest, 1.0);
    EXPECT_EQ(highestAt, 0);
    EXPECT_DOUBLE_EQ(factors.front(), 2.0);
    EXPECT_NEAR(factors.back(), 1.0 + 1.0 / steps, 1e-12);
    EXPECT_NEAR(factors[static_cast<std::size_t>(steps / 2)], 1.5, 1e-12);
    EXPECT_NEAR(covered, 1.5 + 0.5 / steps, 1e-12);
    EXPECT_GT(std::abs(covered - 1.0), 0.49) << "the printed profile would land near the key";
    std::printf("Eqs. 5-6 with n_ib = %d: speed factor %.4f at the first frame, %.4f in the middle, "
                "%.4f at the last; covers %.4f of the path\n",
                inBetweens, factors.front(), factors[static_cast<std::size_t>(steps / 2)], factors.back(), covered);
  }
  // Counting n_f over the whole timeline changes nothing: the floor only removes whole intervals.
  EXPECT_DOUBLE_EQ(printedSpeedFactor(10 + 3, 9), printedSpeedFactor(3, 9));
}

TEST(KeyFrameEasing, FractionIsExactlyZeroAtTheStartAndOneAtTheEnd) {
  for (const Ends e : kAllEnds) {
    EXPECT_EQ(easedFraction(0.0f, e.start, e.end), 0.0f) << e.start << e.end;
    EXPECT_EQ(easedFraction(1.0f, e.start, e.end), 1.0f) << e.start << e.end;
    EXPECT_EQ(easedFraction(-0.5f, e.start, e.end), 0.0f);
    EXPECT_EQ(easedFraction(1.5f, e.start, e.end), 1.0f);
    // The last frame of any in-between count lands exactly on the key.
    for (const int inBetweens : {0, 1, 7, 29, 239}) {
      EXPECT_EQ(fractionAtFrame(inBetweens + 1, inBetweens, e.start, e.end), 1.0f);
    }
  }
}

TEST(KeyFrameEasing, FractionIsMonotoneAndWithinTheUnitInterval) {
  constexpr int kSamples = 4000;
  for (const Ends e : kAllEnds) {
    float previous = 0.0f;
    for (int i = 0; i <= kSamples; ++i) {
      const float f = easedFraction(static_cast<float>(i) / kSamples, e.start, e.end);
      EXPECT_GE(f, previous) << "ease " << e.start << e.end << " at sample " << i;
      EXPECT_GE(f, 0.0f);
      EXPECT_LE(f, 1.0f);
      previous = f;
    }
  }
}

TEST(KeyFrameEasing, NoEasingIsLinear) {
  for (int i = 0; i <= 100; ++i) {
    const float t = static_cast<float>(i) / 100.0f;
    EXPECT_EQ(easedFraction(t, false, false), t);
    EXPECT_EQ(easedSpeed(t, false, false), 1.0f);
  }
}

TEST(KeyFrameEasing, SpeedIsNearZeroAtAnEasedEndAndLinearAtTheOther) {
  constexpr int kInBetweens = 29; // 30 frame steps
  constexpr float kLinearStep = 1.0f / (kInBetweens + 1);
  for (const Ends e : kAllEnds) {
    const float first = fractionAtFrame(1, kInBetweens, e.start, e.end) / kLinearStep;
    const float last =
        (1.0f - fractionAtFrame(kInBetweens, kInBetweens, e.start, e.end)) / kLinearStep;
    // "Near zero": the first or last of 30 steps moves under a tenth of the linear step (the
    // speed itself is exactly 0 on the key).
    if (e.start) {
      EXPECT_LT(first, 0.1f) << "first step, ease " << e.start << e.end;
      EXPECT_EQ(easedSpeed(0.0f, e.start, e.end), 0.0f);
    } else {
      EXPECT_NEAR(first, 1.0f, 0.07f) << "first step, ease " << e.start << e.end;
      EXPECT_EQ(easedSpeed(0.0f, e.start, e.end), 1.0f);
    }
    if (e.end) {
      EXPECT_LT(last, 0.1f) << "last step, ease " << e.start << e.end;
      EXPECT_NEAR(easedSpeed(1.0f, e.start, e.end), 0.0f, 1e-6f);
    } else {
      EXPECT_NEAR(last, 1.0f, 0.07f) << "last step, ease " << e.start << e.end;
      EXPECT_NEAR(easedSpeed(1.0f, e.start, e.end), 1.0f, 1e-6f);
    }
  }
}

TEST(KeyFrameEasing, BothEndsEasedPeaksAtTwiceTheLinearSpeedInTheMiddle) {
  EXPECT_FLOAT_EQ(easedSpeed(0.5f, true, true), 2.0f);
  EXPECT_NEAR(easedFraction(0.5f, true, true), 0.5f, 1e-7f);
  for (const int inBetweens : {9, 29, 59}) {
    const int steps = inBetweens + 1;
    const float linearStep = 1.0f / static_cast<float>(steps);
    float peak = 0.0f;
    int peakAt = -1;
    float sum = 0.0f;
    for (int f = 0; f < steps; ++f) {
      const float step = (fractionAtFrame(f + 1, inBetweens, true, true) - fractionAtFrame(f, inBetweens, true, true));
      sum += step;
      if (step > peak) {
        peak = step;
        peakAt = f;
      }
    }
    // The peak step is the one through the middle (either of the two middle ones when the count
    // is even), within 5 % of twice the linear step; the steps add up to the whole path.
    EXPECT_LE(std::abs(peakAt - (steps - 1) / 2), 1) << "n_ib " << inBetweens;
    EXPECT_NEAR(peak / linearStep, 2.0f, 0.1f) << "n_ib " << inBetweens;
    EXPECT_NEAR(sum, 1.0f, 1e-6f);
  }
}

TEST(KeyFrameEasing, SpeedIsTheDerivativeOfTheFraction) {
  constexpr float h = 1e-3f;
  for (const Ends e : kAllEnds) {
    for (int i = 1; i < 100; ++i) {
      const float t = static_cast<float>(i) / 100.0f;
      const float numeric = (easedFraction(t + h, e.start, e.end) - easedFraction(t - h, e.start, e.end)) / (2.0f * h);
      EXPECT_NEAR(numeric, easedSpeed(t, e.start, e.end), 2e-3f) << "ease " << e.start << e.end << " t " << t;
    }
  }
}

TEST(KeyFrameEasing, SwingLeftThenRightReversesXOnly) {
  // A three-node wisp swings left (-x) into the key and right (+x) out of it, while it keeps
  // falling (-y) and does not move in z.
  const std::vector<glm::vec3> at = {{0.0f, 0.0f, 0.1f}, {-0.05f, -0.1f, 0.1f}, {-0.1f, -0.2f, 0.1f}};
  std::vector<glm::vec3> before = at;
  std::vector<glm::vec3> after = at;
  for (std::size_t i = 0; i < at.size(); ++i) {
    const float along = static_cast<float>(i) / 2.0f;
    before[i] += glm::vec3(0.08f * along, 0.03f, 0.0f); // was to the right and higher
    after[i] += glm::vec3(0.06f * along, -0.02f, 0.0f); // goes back right, keeps falling
  }
  const glm::bvec3 reverses = directionReverses(before, at, after);
  EXPECT_TRUE(reverses.x);
  EXPECT_FALSE(reverses.y);
  EXPECT_FALSE(reverses.z);

  // Per-axis easing over the transition out of this key: x starts slow, y stays linear.
  const glm::bvec3 easeStart = reverses;
  const glm::bvec3 easeEnd(false);
  const glm::vec3 early = easedFractions(0.1f, easeStart, easeEnd);
  EXPECT_LT(early.x, 0.1f * 0.25f);
  EXPECT_EQ(early.y, 0.1f);
  EXPECT_EQ(early.z, 0.1f);
}

TEST(KeyFrameEasing, MeanDirectionDecidesAndAStillAxisDoesNotReverse) {
  // One node moves against the others: the mean still carries on in +y, and +x reverses.
  const std::vector<glm::vec3> before = {{0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 0.0f}};
  const std::vector<glm::vec3> at = {{0.1f, 0.1f, 0.0f}, {0.1f, 0.1f, 0.0f}, {0.1f, -0.05f, 0.0f}};
  const std::vector<glm::vec3> after = {{0.0f, 0.2f, 0.0f}, {0.0f, 0.2f, 0.1f}, {0.0f, 0.0f, -0.1f}};
  const glm::bvec3 reverses = directionReverses(before, at, after);
  EXPECT_TRUE(reverses.x);
  EXPECT_FALSE(reverses.y);  // into: +0.15, out of: +0.25
  EXPECT_FALSE(reverses.z);  // still into the key (zero mean): no reversal, whatever comes after

  // Standing still on both sides, or stopping after the key, is never a reversal.
  EXPECT_EQ(directionReverses(at, at, at), glm::bvec3(false));
  EXPECT_EQ(directionReverses(before, at, at), glm::bvec3(false));
}

TEST(KeyFrameEasing, DirectionCheckRejectsMismatchedWisps) {
  const std::vector<glm::vec3> three(3, glm::vec3(0.0f));
  const std::vector<glm::vec3> two(2, glm::vec3(0.0f));
  const std::vector<glm::vec3> none;
  EXPECT_THROW(directionReverses(three, two, three), std::invalid_argument);
  EXPECT_THROW(directionReverses(three, three, two), std::invalid_argument);
  EXPECT_THROW(directionReverses(none, none, none), std::invalid_argument);
}
