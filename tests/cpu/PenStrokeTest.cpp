// PenStroke and TabletInput: strokes begin on tip down and end exactly once, on tip lift, on
// leaving range or when the device is lost mid-stroke (also through a replayed unplug).
#include <gtest/gtest.h>

#include <vector>

#include "HidTestDescriptors.h"
#include "PenStroke.h"
#include "TabletInput.h"

using namespace hs::app::input;
using namespace hs::test;

namespace {

PenSample sample(bool inRange, bool tip, double x, float pressure, double time) {
  PenSample s;
  s.inRange = inRange;
  s.tip = tip;
  s.x = x;
  s.pressure = pressure;
  s.time = time;
  return s;
}

std::vector<uint8_t> genericReport(bool inRange, bool tip, uint32_t x, uint32_t pressure) {
  using namespace generic;
  return packReport(kReportId, kDataBytes,
                    {{kTipBit, 1, tip}, {kInRangeBit, 1, inRange}, {kXBit, kXYSize, x},
                     {kPressureBit, kPressureSize, pressure}});
}

} // namespace

TEST(PenStroke, HoverMakesNoStroke) {
  PenStroke stroke;
  EXPECT_FALSE(stroke.feed(sample(true, false, 0.1, 0.0f, 0.0)));
  EXPECT_FALSE(stroke.feed(sample(false, false, 0.1, 0.0f, 0.1)));
  EXPECT_FALSE(stroke.active());
  EXPECT_FALSE(stroke.deviceLost(0.2)) << "nothing to end";
}

TEST(PenStroke, BeginContinueEndOnTipLift) {
  PenStroke stroke;
  const auto begin = stroke.feed(sample(true, true, 0.1, 0.3f, 1.0));
  ASSERT_TRUE(begin);
  EXPECT_EQ(begin->kind, StrokeEventKind::Begin);
  EXPECT_EQ(begin->sample.x, 0.1);
  const auto cont = stroke.feed(sample(true, true, 0.2, 0.6f, 1.1));
  ASSERT_TRUE(cont);
  EXPECT_EQ(cont->kind, StrokeEventKind::Continue);
  const auto end = stroke.feed(sample(true, false, 0.25, 0.0f, 1.2));
  ASSERT_TRUE(end);
  EXPECT_EQ(end->kind, StrokeEventKind::End);
  EXPECT_EQ(end->reason, StrokeEndReason::TipLifted);
  EXPECT_EQ(end->sample.x, 0.2) << "ends on the last point drawn";
  EXPECT_EQ(end->sample.pressure, 0.6f);
  EXPECT_EQ(end->sample.time, 1.2);
  EXPECT_FALSE(stroke.active());
  EXPECT_FALSE(stroke.feed(sample(true, false, 0.3, 0.0f, 1.3)));
}

TEST(PenStroke, EndsWhenPenLeavesRange) {
  PenStroke stroke;
  ASSERT_TRUE(stroke.feed(sample(true, true, 0.1, 0.3f, 0.0)));
  const auto end = stroke.feed(sample(false, true, 0.9, 0.9f, 0.5));
  ASSERT_TRUE(end);
  EXPECT_EQ(end->reason, StrokeEndReason::LeftRange);
  EXPECT_EQ(end->sample.x, 0.1);
}

TEST(PenStroke, DeviceLostMidStrokeEndsItOnce) {
  PenStroke stroke;
  ASSERT_TRUE(stroke.feed(sample(true, true, 0.4, 0.5f, 3.0)));
  const auto end = stroke.deviceLost(3.5);
  ASSERT_TRUE(end);
  EXPECT_EQ(end->kind, StrokeEventKind::End);
  EXPECT_EQ(end->reason, StrokeEndReason::DeviceLost);
  EXPECT_EQ(end->sample.x, 0.4);
  EXPECT_EQ(end->sample.time, 3.5);
  EXPECT_FALSE(stroke.deviceLost(3.6)) << "a second loss ends nothing";
}

TEST(PenStroke, UnpluggedTabletEndsStrokeThroughTabletInput) {
  ReportRecording r;
  r.descriptor = kGenericPen;
  r.reports = {{0.00, genericReport(true, false, 100, 0)},
               {0.01, genericReport(true, true, 200, 1000)},
               {0.02, genericReport(true, true, 300, 2000)}};
  r.deviceLostAt = 0.02;
  TabletInput input(std::make_unique<ReplayTablet>(r));
  std::vector<StrokeEvent> events;
  for (int i = 0; i < 10 && input.connected(); ++i)
    for (const StrokeEvent& e : input.poll(0)) events.push_back(e);
  EXPECT_FALSE(input.connected());
  ASSERT_EQ(events.size(), 3u);
  EXPECT_EQ(events[0].kind, StrokeEventKind::Begin);
  EXPECT_EQ(events[1].kind, StrokeEventKind::Continue);
  EXPECT_EQ(events[2].kind, StrokeEventKind::End);
  EXPECT_EQ(events[2].reason, StrokeEndReason::DeviceLost);
  EXPECT_DOUBLE_EQ(events[2].sample.x, 300.0 / generic::kXYMax);
  EXPECT_FALSE(input.lastSample());
  EXPECT_TRUE(input.poll(0).empty()) << "a lost tablet stays quiet";
}

TEST(PenStroke, ShortReportMidStrokeDoesNotEndIt) {
  ReportRecording r;
  r.descriptor = kGenericPen;
  std::vector<uint8_t> truncated = genericReport(true, false, 0, 0);
  truncated.resize(4);
  r.reports = {{0.0, genericReport(true, true, 10, 100)}, {0.1, truncated}, {0.2, genericReport(true, true, 20, 100)},
               {0.3, genericReport(true, false, 20, 0)}};
  TabletInput input(std::make_unique<ReplayTablet>(r), [](const std::string&) {});
  std::vector<StrokeEventKind> kinds;
  while (input.connected())
    for (const StrokeEvent& e : input.poll(0)) kinds.push_back(e.kind);
  EXPECT_EQ(kinds, (std::vector<StrokeEventKind>{StrokeEventKind::Begin, StrokeEventKind::Continue,
                                                  StrokeEventKind::End}));
  EXPECT_EQ(input.decoder().droppedShort(), 1u);
}
