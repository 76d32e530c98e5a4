// FrameReport's phase summaries on frame and pass times given by hand (no device needed).
#include <gtest/gtest.h>

#include "FrameReport.h"

namespace {

TEST(FrameReport, MedianAndPercentileOfEachPhaseWithoutItsFirstFrame) {
  hs::app::FrameReport report;
  report.add({"orbit", 1000.0, 900.0, {{"render", 900.0}}, 1.0f, 100}); // the switch to the phase: left out
  for (int i = 1; i <= 20; ++i) {
    hs::app::FrameSample sample{"orbit", static_cast<double>(i), 0.0, {}, 0.5f, 50, 0.25 * i};
    sample.measuredCompensation = i > 5; // the measurement finished after the fifth frame
    if (i % 2) {
      // Every drawing frame renders; every third of them also forms strands.
      sample.gpuMs = 5.0;
      if (i % 3 == 0) sample.passMs.emplace_back("strand formation", static_cast<double>(i));
      sample.passMs.emplace_back("render", 5.0 - (i % 3 == 0 ? 1.0 : 0.0));
    }
    report.add(sample);
  }
  report.add({"idle", 7.0, 0.0, {}, 1.0f, 100});
  const auto phases = report.summary();
  ASSERT_EQ(phases.size(), 2u);
  EXPECT_EQ(phases[0].phase, "orbit");
  EXPECT_EQ(phases[0].frames, 20u);
  EXPECT_EQ(phases[0].medianMs, 10.0);
  EXPECT_EQ(phases[0].p95Ms, 19.0);
  EXPECT_EQ(phases[0].medianGpuMs, 5.0) << "only the frames that drew";
  EXPECT_EQ(phases[0].medianPresentMs, 2.5) << "a quarter of each frame presenting";
  EXPECT_EQ(phases[0].medianRestMs, 7.5);
  EXPECT_EQ(phases[0].medianLevel, 0.5);
  EXPECT_EQ(phases[0].medianStrandsDrawn, 50u);
  EXPECT_EQ(phases[0].measuredCompensationFrames, 15u);
  EXPECT_EQ(phases[1].measuredCompensationFrames, 0u);
  // Each pass's median over the frames that ran it, in the order the passes first came: render in
  // the 10 odd frames (4 ms in three of them), formation in frames 3, 9 and 15.
  ASSERT_EQ(phases[0].medianPassMs.size(), 2u);
  EXPECT_EQ(phases[0].medianPassMs[0].first, "render");
  EXPECT_EQ(phases[0].medianPassMs[0].second, 5.0);
  EXPECT_EQ(phases[0].medianPassMs[1].first, "strand formation");
  EXPECT_EQ(phases[0].medianPassMs[1].second, 9.0);
  EXPECT_TRUE(phases[1].medianPassMs.empty()) << "a frame that drew nothing ran no pass";
  EXPECT_EQ(phases[1].frames, 1u) << "a phase of one frame keeps it";
  EXPECT_EQ(phases[1].medianMs, 7.0);
}

TEST(FrameReport, TheCompensationCurveGoesThroughJsonAsItWas) {
  const hs::app::CompensationCurve curve{{0.015625f, 0.25f}, {30.0f, 4.0f}, {true, false}, 1522.5f};
  const auto back = hs::app::compensationFromJson(hs::app::compensationJson(curve));
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->levels, curve.levels);
  EXPECT_EQ(back->pixels, curve.pixels);
  EXPECT_EQ(back->reduced, curve.reduced);
  EXPECT_EQ(back->pixelsPerUnit, curve.pixelsPerUnit);
  EXPECT_FALSE(hs::app::compensationFromJson(hs::app::compensationJson(std::nullopt)).has_value());
  nlohmann::json uneven = hs::app::compensationJson(curve);
  uneven["reduced"] = {true};
  EXPECT_THROW(hs::app::compensationFromJson(uneven), std::runtime_error);
  EXPECT_THROW(hs::app::compensationFromJson(nlohmann::json{{"levels", {0.5}}}), std::runtime_error);
}

} // namespace
