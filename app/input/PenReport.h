// Pen samples from raw HID input reports. The decoder finds the pen's fields in a parsed report
// descriptor (position, tip pressure, tilt, switches; standard digitizer usages or the same usages
// on Wacom's vendor page) and turns each report into a PenSample in device-independent units.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "HidDescriptor.h"

namespace hs::app::input {

struct PenSample {
  bool inRange = false; // the pen is close enough to be tracked
  bool tip = false;     // the tip touches the surface
  bool barrel = false;  // the side button is held
  bool eraser = false;  // the eraser end (or the invert state) is in use
  double x = 0.0;       // 0..1 over the logical range, left to right
  double y = 0.0;       // 0..1 over the logical range, top to bottom
  float pressure = 0.0f; // 0..1
  float tiltX = 0.0f;   // degrees from vertical in the X-Z plane, positive to the right
  float tiltY = 0.0f;   // degrees from vertical in the Y-Z plane, positive towards the user
  double time = 0.0;    // seconds, on the clock of whoever read the report

  bool operator==(const PenSample&) const = default;
};

// Usage pages and usages the decoder looks for (HID Usage Tables 1.3).
inline constexpr uint32_t kPageGenericDesktop = 0x01;
inline constexpr uint32_t kPageDigitizer = 0x0D;
inline constexpr uint32_t kPageWacomVendor = 0xFF0D;
inline constexpr uint32_t kUsageX = 0x30, kUsageY = 0x31;                     // generic desktop
inline constexpr uint32_t kUsageTipPressure = 0x30, kUsageInRange = 0x32, kUsageInvert = 0x3C,
                          kUsageXTilt = 0x3D, kUsageYTilt = 0x3E, kUsageTipSwitch = 0x42,
                          kUsageBarrelSwitch = 0x44, kUsageEraser = 0x45;     // digitizer
inline constexpr uint32_t kCollectionFinger = (kPageDigitizer << 16) | 0x22;
inline constexpr uint32_t kApplicationTouchScreen = (kPageDigitizer << 16) | 0x04;
inline constexpr uint32_t kApplicationTouchPad = (kPageDigitizer << 16) | 0x05;

// The standard (page << 16) | usage a field means. Wacom's vendor page 0xFF0D repeats standard
// usages with the standard page in the high byte of the usage ID: 0x00 or 0x0D for the digitizer
// page (0xFF0D:0x0030 is tip pressure) and 0x01 for generic desktop (0xFF0D:0x0130 is X). Other
// vendor usages, and every other page, map to themselves.
uint32_t standardUsage(uint32_t usagePage, uint32_t usage);

// Tilt in degrees from a tilt field's value. With a rotation unit (degrees 0x14 or radians 0x12)
// the value is mapped through the physical range and the unit exponent. Without one, the value is
// taken relative to the centre of the logical range (0 for signed fields, (min + max + 1) / 2 for
// unsigned ones) as one degree per unit when half the range is at most 90 (Wacom's convention,
// about ±64), and otherwise scaled so that the range's end is 90 degrees. Clamped to ±90.
float tiltDegrees(const HidField& field, int64_t value);

// Receives the decoder's warnings (short reports, unknown report IDs); nullptr writes to stderr.
using WarningSink = std::function<void(const std::string&)>;

class PenReportDecoder {
public:
  // Throws std::runtime_error when no input report carries absolute X and Y together with a tip
  // switch, an in-range bit or tip pressure (touch and finger reports do not count).
  explicit PenReportDecoder(const HidDescriptor& descriptor, WarningSink warn = nullptr);

  // The sample in one raw report (its first byte is the report ID when the descriptor uses IDs),
  // or nothing when the report is dropped: shorter than the descriptor says (counted in
  // droppedShort()), of an ID the descriptor does not declare (unknownReportIds()), or a known
  // report that carries no pen (otherReports(), e.g. the pad's buttons). Longer reports are read
  // and their extra bytes ignored. Warnings go out on the 1st, 2nd, 4th, 8th, ... of a kind.
  std::optional<PenSample> decode(std::span<const uint8_t> report, double time);

  uint64_t decoded() const { return mDecoded; }
  uint64_t droppedShort() const { return mDroppedShort; }
  uint64_t unknownReportIds() const { return mUnknownIds; }
  uint64_t otherReports() const { return mOther; }

  std::vector<uint8_t> penReportIds() const;
  // Width over height of the area X and Y cover: from the physical ranges when X and Y share a
  // unit, else from the logical ranges.
  double aspect() const { return mAspect; }

private:
  struct Layout {
    std::size_t byteLength = 0; // with the ID byte
    std::optional<HidField> x, y, pressure, tiltX, tiltY, inRange, tip, barrel, eraser, invert;
  };

  void warn(uint64_t count, const std::string& message) const;

  bool mUsesIds = false;
  std::map<uint8_t, Layout> mPens;
  std::map<uint8_t, std::size_t> mOtherLengths;
  double mAspect = 1.0;
  WarningSink mWarn;
  uint64_t mDecoded = 0, mDroppedShort = 0, mUnknownIds = 0, mOther = 0;
};

} // namespace hs::app::input
