// FrameReport's phase summaries on frame times given by hand (no device needed).
#include <gtest/gtest.h>

#include "FrameReport.h"

namespace {

TEST(FrameReport, MedianAndPercentileOfEachPhaseWithoutItsFirstFrame) {
  hs::app::FrameReport report;
  report.add({"orbit", 1000.0, 900.0, 1.0f, 100}); // the switch to the phase: left out
  for (int i = 1; i <= 20; ++i) report.add({"orbit", static_cast<double>(i), i % 2 ? 5.0 : 0.0, 0.5f, 50});
  report.add({"idle", 7.0, 0.0, 1.0f, 100});
  const auto phases = report.summary();
  ASSERT_EQ(phases.size(), 2u);
  EXPECT_EQ(phases[0].phase, "orbit");
  EXPECT_EQ(phases[0].frames, 20u);
  EXPECT_EQ(phases[0].medianMs, 10.0);
  EXPECT_EQ(phases[0].p95Ms, 19.0);
  EXPECT_EQ(phases[0].medianGpuMs, 5.0) << "only the frames that drew";
  EXPECT_EQ(phases[0].medianLevel, 0.5);
  EXPECT_EQ(phases[0].medianStrandsDrawn, 50u);
  EXPECT_EQ(phases[1].frames, 1u) << "a phase of one frame keeps it";
  EXPECT_EQ(phases[1].medianMs, 7.0);
}

} // namespace
