// PenReportDecoder: samples decoded from reports built field by field for the project's own
// descriptors (generic digitizer, Wacom-style vendor page, no report IDs); out-of-range, short,
// long and unknown reports; tilt units; the full-reporting mode switch and its refusal.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "HidTestDescriptors.h"
#include "PenReport.h"
#include "TabletDevice.h"

using namespace hs::app::input;
using namespace hs::test;

namespace {

struct Warnings {
  std::vector<std::string> lines;
  WarningSink sink() {
    return [this](const std::string& s) { lines.push_back(s); };
  }
};

std::vector<uint8_t> genericReport(bool tip, bool barrel, bool eraser, bool inRange, uint32_t x, uint32_t y,
                                   uint32_t pressure, int32_t tiltX, int32_t tiltY) {
  using namespace generic;
  return packReport(kReportId, kDataBytes,
                    {{kTipBit, 1, tip}, {kBarrelBit, 1, barrel}, {kEraserBit, 1, eraser}, {kInRangeBit, 1, inRange},
                     {kXBit, kXYSize, x}, {kYBit, kXYSize, y}, {kPressureBit, kPressureSize, pressure},
                     {kTiltXBit, kTiltSize, tiltX}, {kTiltYBit, kTiltSize, tiltY}});
}

std::vector<uint8_t> wacomReport(bool tip, bool eraser, bool inRange, uint32_t x, uint32_t y, uint32_t pressure,
                                 int32_t tiltX, int32_t tiltY) {
  using namespace wacom;
  return packReport(kReportId, kDataBytes,
                    {{kTipBit, 1, tip}, {kEraserBit, 1, eraser}, {kInRangeBit, 1, inRange}, {kXBit, kXYSize, x},
                     {kYBit, kXYSize, y}, {kPressureBit, kPressureSize, pressure}, {kTiltXBit, kTiltSize, tiltX},
                     {kTiltYBit, kTiltSize, tiltY}});
}

} // namespace

TEST(PenReport, GenericPenSample) {
  using namespace generic;
  PenReportDecoder decoder(parseHidDescriptor(kGenericPen));
  EXPECT_EQ(decoder.penReportIds(), std::vector<uint8_t>{kReportId});
  const uint32_t x = 40000, y = 1234, pressure = 3000;
  const int32_t tiltX = -21, tiltY = 42;
  const auto s = decoder.decode(genericReport(true, true, false, true, x, y, pressure, tiltX, tiltY), 1.25);
  ASSERT_TRUE(s);
  EXPECT_TRUE(s->inRange);
  EXPECT_TRUE(s->tip);
  EXPECT_TRUE(s->barrel);
  EXPECT_FALSE(s->eraser);
  EXPECT_DOUBLE_EQ(s->x, double(x) / kXYMax);
  EXPECT_DOUBLE_EQ(s->y, double(y) / kXYMax);
  EXPECT_FLOAT_EQ(s->pressure, float(double(pressure) / kPressureMax));
  // Physical -90..90 degrees over logical -63..63.
  EXPECT_NEAR(s->tiltX, double(tiltX) * kTiltPhysicalMax / kTiltLogicalMax, 1e-4);
  EXPECT_NEAR(s->tiltY, double(tiltY) * kTiltPhysicalMax / kTiltLogicalMax, 1e-4);
  EXPECT_EQ(s->time, 1.25);
  EXPECT_EQ(decoder.decoded(), 1u);
  EXPECT_NEAR(decoder.aspect(), kWidthInches / kHeightInches, 1e-12);
}

TEST(PenReport, ExtremesOfEveryField) {
  using namespace generic;
  PenReportDecoder decoder(parseHidDescriptor(kGenericPen));
  const auto hi = decoder.decode(genericReport(true, false, false, true, kXYMax, kXYMax, kPressureMax,
                                               kTiltLogicalMax, -kTiltLogicalMax), 0.0);
  ASSERT_TRUE(hi);
  EXPECT_EQ(hi->x, 1.0);
  EXPECT_EQ(hi->y, 1.0);
  EXPECT_EQ(hi->pressure, 1.0f);
  EXPECT_NEAR(hi->tiltX, kTiltPhysicalMax, 1e-4);
  EXPECT_NEAR(hi->tiltY, -kTiltPhysicalMax, 1e-4);
  const auto lo = decoder.decode(genericReport(true, false, false, true, 0, 0, 0, 0, 0), 0.0);
  ASSERT_TRUE(lo);
  EXPECT_EQ(lo->x, 0.0);
  EXPECT_EQ(lo->pressure, 0.0f);
  EXPECT_EQ(lo->tiltX, 0.0f);
}

TEST(PenReport, EraserAndInvert) {
  using namespace generic;
  PenReportDecoder decoder(parseHidDescriptor(kGenericPen));
  const auto eraser = decoder.decode(genericReport(true, false, true, true, 1, 1, 100, 0, 0), 0.0);
  ASSERT_TRUE(eraser);
  EXPECT_TRUE(eraser->eraser);
  const auto inverted = decoder.decode(packReport(kReportId, kDataBytes, {{kInvertBit, 1, 1}, {kInRangeBit, 1, 1}}), 0.0);
  ASSERT_TRUE(inverted);
  EXPECT_TRUE(inverted->eraser);
  EXPECT_FALSE(inverted->tip);
}

TEST(PenReport, OutOfRangeReportLiftsTip) {
  PenReportDecoder decoder(parseHidDescriptor(kGenericPen));
  // Some pens leave stale tip and pressure bits in their last report; out of range wins.
  const auto s = decoder.decode(genericReport(true, false, false, false, 500, 600, 2000, 10, 10), 2.0);
  ASSERT_TRUE(s);
  EXPECT_FALSE(s->inRange);
  EXPECT_FALSE(s->tip);
  EXPECT_EQ(s->pressure, 0.0f);
}

TEST(PenReport, ShortReportIsDroppedAndCounted) {
  Warnings w;
  PenReportDecoder decoder(parseHidDescriptor(kGenericPen), w.sink());
  std::vector<uint8_t> report = genericReport(true, false, false, true, 1, 2, 3, 0, 0);
  const std::size_t full = report.size();
  report.pop_back();
  EXPECT_FALSE(decoder.decode(report, 0.0));
  EXPECT_EQ(decoder.droppedShort(), 1u);
  ASSERT_EQ(w.lines.size(), 1u);
  EXPECT_NE(w.lines[0].find(std::to_string(report.size()) + " bytes"), std::string::npos) << w.lines[0];
  EXPECT_NE(w.lines[0].find("says " + std::to_string(full)), std::string::npos) << w.lines[0];
  EXPECT_FALSE(decoder.decode(std::vector<uint8_t>{}, 0.0)) << "an empty report";
  EXPECT_EQ(decoder.droppedShort(), 2u);
  EXPECT_FALSE(decoder.decode(std::vector<uint8_t>{generic::kReportId}, 0.0)) << "the ID alone";
  EXPECT_EQ(decoder.droppedShort(), 3u);
  EXPECT_EQ(w.lines.size(), 2u) << "warnings on the 1st and 2nd, not the 3rd";
  EXPECT_EQ(decoder.decoded(), 0u);
}

TEST(PenReport, LongerReportIsRead) {
  PenReportDecoder decoder(parseHidDescriptor(kGenericPen));
  std::vector<uint8_t> report = genericReport(true, false, false, true, 7, 8, 9, 0, 0);
  report.resize(64, 0xEE); // padded to a full USB packet
  const auto s = decoder.decode(report, 0.0);
  ASSERT_TRUE(s);
  EXPECT_DOUBLE_EQ(s->x, 7.0 / generic::kXYMax);
  EXPECT_EQ(decoder.droppedShort(), 0u);
}

TEST(PenReport, UnknownReportIdIsCounted) {
  Warnings w;
  PenReportDecoder decoder(parseHidDescriptor(kGenericPen), w.sink());
  std::vector<uint8_t> report = genericReport(true, false, false, true, 1, 2, 3, 0, 0);
  report[0] = 0x07;
  EXPECT_FALSE(decoder.decode(report, 0.0));
  EXPECT_EQ(decoder.unknownReportIds(), 1u);
  EXPECT_EQ(decoder.droppedShort(), 0u);
  ASSERT_EQ(w.lines.size(), 1u);
  EXPECT_NE(w.lines[0].find("ID 7"), std::string::npos) << w.lines[0];
}

TEST(PenReport, WacomVendorPageSample) {
  using namespace wacom;
  PenReportDecoder decoder(parseHidDescriptor(kWacomPen));
  EXPECT_EQ(decoder.penReportIds(), std::vector<uint8_t>{kReportId});
  const uint32_t x = 0xABCDEF, y = 0x123456, pressure = 4321;
  const int32_t tiltX = 100, tiltY = -127;
  const auto s = decoder.decode(wacomReport(true, false, true, x, y, pressure, tiltX, tiltY), 0.5);
  ASSERT_TRUE(s);
  EXPECT_TRUE(s->tip);
  EXPECT_TRUE(s->inRange);
  EXPECT_DOUBLE_EQ(s->x, double(x) / kXMax);
  EXPECT_DOUBLE_EQ(s->y, double(y) / kYMax);
  EXPECT_FLOAT_EQ(s->pressure, float(double(pressure) / kPressureMax));
  // No unit and a half range of 127 (> 90): scaled so that 127 is 90 degrees.
  EXPECT_NEAR(s->tiltX, tiltX * 90.0 / kTiltLogicalMax, 1e-4);
  EXPECT_NEAR(s->tiltY, -90.0, 1e-4);
  EXPECT_NEAR(decoder.aspect(), double(kXMax) / kYMax, 1e-12) << "no units: the logical ranges";

  const auto eraser = decoder.decode(wacomReport(true, true, true, x, y, pressure, 0, 0), 0.6);
  ASSERT_TRUE(eraser);
  EXPECT_TRUE(eraser->eraser);
}

TEST(PenReport, PadReportIsNotAPen) {
  Warnings w;
  PenReportDecoder decoder(parseHidDescriptor(kWacomPen), w.sink());
  EXPECT_FALSE(decoder.decode(packReport(wacom::kPadReportId, 1, {{0, 8, 0x81}}), 0.0));
  EXPECT_EQ(decoder.otherReports(), 1u);
  EXPECT_EQ(decoder.unknownReportIds(), 0u);
  EXPECT_TRUE(w.lines.empty());
}

TEST(PenReport, NoReportIds) {
  using namespace noid;
  PenReportDecoder decoder(parseHidDescriptor(kNoIdPen));
  EXPECT_EQ(decoder.penReportIds(), std::vector<uint8_t>{0});
  const uint32_t x = 0xA5C, y = 0x3F1, pressure = 77;
  const auto s = decoder.decode(packReport(0, kDataBytes, {{kTipBit, 1, 1}, {kInRangeBit, 1, 1}, {kXBit, kXYSize, x},
                                                           {kYBit, kXYSize, y}, {kPressureBit, kPressureSize, pressure}}),
                                0.0);
  ASSERT_TRUE(s);
  EXPECT_DOUBLE_EQ(s->x, double(x) / kXYMax);
  EXPECT_DOUBLE_EQ(s->y, double(y) / kXYMax);
  EXPECT_FLOAT_EQ(s->pressure, float(double(pressure) / kPressureMax));
  EXPECT_EQ(s->tiltX, 0.0f) << "no tilt fields";
  EXPECT_FALSE(decoder.decode(std::vector<uint8_t>(kDataBytes - 1, 0), 0.0));
  EXPECT_EQ(decoder.droppedShort(), 1u);
}

TEST(PenReport, DescriptorWithoutPenIsRejected) {
  // A mouse: buttons and relative X/Y.
  const std::vector<uint8_t> mouse = {0x05, 0x01, 0x09, 0x02, 0xA1, 0x01, 0x05, 0x09, 0x19, 0x01, 0x29, 0x03,
                                      0x15, 0x00, 0x25, 0x01, 0x75, 0x01, 0x95, 0x03, 0x81, 0x02, 0x95, 0x05,
                                      0x81, 0x03, 0x05, 0x01, 0x09, 0x30, 0x09, 0x31, 0x15, 0x81, 0x25, 0x7F,
                                      0x75, 0x08, 0x95, 0x02, 0x81, 0x06, 0xC0};
  const HidDescriptor d = parseHidDescriptor(mouse);
  try {
    PenReportDecoder decoder(d);
    FAIL() << "a mouse was taken for a pen";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no input report with a pen"), std::string::npos) << e.what();
  }
}

TEST(PenReport, StandardUsageOfWacomVendorPage) {
  EXPECT_EQ(standardUsage(0xFF0D, 0x0130), 0x00010030u);
  EXPECT_EQ(standardUsage(0xFF0D, 0x0030), 0x000D0030u);
  EXPECT_EQ(standardUsage(0xFF0D, 0x0D42), 0x000D0042u);
  EXPECT_EQ(standardUsage(0xFF0D, 0x0930), 0xFF0D0930u) << "other sub-pages stay vendor usages";
  EXPECT_EQ(standardUsage(0x0D, 0x30), 0x000D0030u);
}

TEST(PenReport, TiltUnits) {
  HidField wacomStyle; // unsigned 0..127 without unit, 64 is vertical: one degree per unit
  wacomStyle.bitSize = 7;
  wacomStyle.logicalMax = 127;
  EXPECT_EQ(tiltDegrees(wacomStyle, 64), 0.0f);
  EXPECT_EQ(tiltDegrees(wacomStyle, 64 + 30), 30.0f);
  EXPECT_EQ(tiltDegrees(wacomStyle, 0), -64.0f);

  HidField radians; // -1.57..1.57 rad as -157..157 with exponent -2
  radians.bitSize = 16;
  radians.logicalMin = -157;
  radians.logicalMax = 157;
  radians.physicalMin = -157;
  radians.physicalMax = 157;
  radians.isSigned = true;
  radians.unit = 0x12;
  radians.unitExponent = -2;
  EXPECT_NEAR(tiltDegrees(radians, 100), 1.00 * 180.0 / std::numbers::pi, 1e-3);

  HidField wide; // a large signed range without unit: the end is 90 degrees
  wide.bitSize = 16;
  wide.logicalMin = -9000;
  wide.logicalMax = 9000;
  wide.isSigned = true;
  EXPECT_NEAR(tiltDegrees(wide, 4500), 45.0, 1e-4);
  EXPECT_EQ(tiltDegrees(wide, -9000), -90.0f);
}

TEST(PenReport, FullReportingRequestForWacom) {
  const HidDescriptor d = parseHidDescriptor(kWacomPen);
  const auto request = fullReportingRequest(kVendorWacom, d);
  ASSERT_TRUE(request);
  EXPECT_EQ(*request, (std::vector<uint8_t>{wacom::kModeReportId, 2}));
  EXPECT_FALSE(fullReportingRequest(0x1234, d)) << "another vendor";
  EXPECT_FALSE(fullReportingRequest(kVendorWacom, parseHidDescriptor(kGenericPen))) << "no feature report 2";
}

TEST(PenReport, RefusedModeSwitchFallsBackToReports) {
  const HidDescriptor d = parseHidDescriptor(kWacomPen);
  Warnings w;
  std::vector<uint8_t> sent;
  const ModeSwitch result = switchToFullReporting(
      kVendorWacom, d,
      [&sent](std::span<const uint8_t> r) -> std::optional<std::string> {
        sent.assign(r.begin(), r.end());
        return std::string("LIBUSB_ERROR_PIPE");
      },
      w.sink());
  EXPECT_EQ(result, ModeSwitch::Refused);
  EXPECT_EQ(sent, *fullReportingRequest(kVendorWacom, d));
  ASSERT_EQ(w.lines.size(), 1u);
  EXPECT_NE(w.lines[0].find("LIBUSB_ERROR_PIPE"), std::string::npos) << w.lines[0];
  // The device keeps sending what its descriptor describes, and that still decodes.
  PenReportDecoder decoder(d);
  EXPECT_TRUE(decoder.decode(wacomReport(true, false, true, 1, 2, 3, 0, 0), 0.0));

  const ModeSwitch ok = switchToFullReporting(
      kVendorWacom, d, [](std::span<const uint8_t>) -> std::optional<std::string> { return std::nullopt; },
      w.sink());
  EXPECT_EQ(ok, ModeSwitch::Switched);
  bool called = false;
  const ModeSwitch none = switchToFullReporting(
      0x1234, d, [&called](std::span<const uint8_t>) -> std::optional<std::string> { called = true; return std::nullopt; },
      w.sink());
  EXPECT_EQ(none, ModeSwitch::NotNeeded);
  EXPECT_FALSE(called);
}
