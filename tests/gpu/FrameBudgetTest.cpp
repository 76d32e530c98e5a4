// The frame budget on frame times given by hand (no device needed; it lives with the renderer).
#include <gtest/gtest.h>

#include "FrameBudget.h"

namespace {

using hs::app::FrameBudget;

TEST(FrameBudget, HoldsTheRateOfAFrameTimeProportionalToTheLevel) {
  const FrameBudget budget(30.0);
  // A hairstyle whose full density takes 200 ms a frame, plus 5 ms of the rest.
  const auto frameMs = [](float level) { return 5.0 + 200.0 * level; };
  float level = 1.0f;
  for (int frame = 0; frame < 30; ++frame) level = budget.next(level, frameMs(level), true);
  EXPECT_LE(frameMs(level), budget.targetMs());
  EXPECT_GE(frameMs(level), 0.6 * budget.targetMs()) << "not lower than it needs to be";
}

TEST(FrameBudget, RefinesToFullDensityOnceNothingMoves) {
  const FrameBudget budget(30.0);
  float level = FrameBudget::kLowest;
  int frames = 0;
  while (level < 1.0f && frames < 100) level = budget.next(level, 500.0, false), ++frames;
  EXPECT_EQ(level, 1.0f);
  EXPECT_LE(frames, 6);
}

TEST(FrameBudget, StaysInItsRangeAndRefusesAbsurdRates) {
  const FrameBudget budget(60.0);
  EXPECT_EQ(budget.next(1.0f, 1.0, true), 1.0f);
  EXPECT_EQ(budget.next(FrameBudget::kLowest, 1e6, true), FrameBudget::kLowest);
  EXPECT_GE(budget.next(1.0f, 1e6, true), 0.25f) << "at most a quarter down in one frame";
  EXPECT_THROW(FrameBudget(0.0), std::invalid_argument);
  EXPECT_THROW(FrameBudget(-5.0), std::invalid_argument);
}

} // namespace
