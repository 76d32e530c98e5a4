// Report descriptors written item by item for the tablet tests, with the layout each one implies
// (worked out by hand from the items, independently of the parser), and a packer that builds raw
// reports from field values.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <vector>

namespace hs::test {

// A generic digitizer pen, report ID 2: five 1-bit switches and 3 bits of padding, 16-bit X and Y
// (logical 0..65535, physically 10 x 6.25 inches), 12-bit tip pressure (its usage written as an
// extended 32-bit usage while the page is generic desktop), two signed 7-bit tilts (logical
// -63..63, physical -90..90 degrees) and 6 bits of padding. X, Y and pressure sit between Push
// and Pop.
inline const std::vector<uint8_t> kGenericPen = {
    0x05, 0x0D,             // Usage Page (Digitizer)
    0x09, 0x02,             // Usage (Pen)
    0xA1, 0x01,             // Collection (Application)
    0x85, 0x02,             //   Report ID (2)
    0x09, 0x20,             //   Usage (Stylus)
    0xA1, 0x00,             //   Collection (Physical)
    0x09, 0x42,             //     Usage (Tip Switch)
    0x09, 0x44,             //     Usage (Barrel Switch)
    0x09, 0x45,             //     Usage (Eraser)
    0x09, 0x3C,             //     Usage (Invert)
    0x09, 0x32,             //     Usage (In Range)
    0x15, 0x00,             //     Logical Minimum (0)
    0x25, 0x01,             //     Logical Maximum (1)
    0x75, 0x01,             //     Report Size (1)
    0x95, 0x05,             //     Report Count (5)
    0x81, 0x02,             //     Input (Data, Variable, Absolute)
    0x95, 0x03,             //     Report Count (3)
    0x81, 0x03,             //     Input (Constant, Variable)
    0xA4,                   //     Push
    0x05, 0x01,             //     Usage Page (Generic Desktop)
    0x09, 0x30,             //     Usage (X)
    0x26, 0xFF, 0xFF,       //     Logical Maximum (65535: unsigned, the minimum is 0)
    0x35, 0x00,             //     Physical Minimum (0)
    0x46, 0x10, 0x27,       //     Physical Maximum (10000)
    0x65, 0x13,             //     Unit (inch)
    0x55, 0x0D,             //     Unit Exponent (-3)
    0x75, 0x10,             //     Report Size (16)
    0x95, 0x01,             //     Report Count (1)
    0x81, 0x02,             //     Input (Data, Variable, Absolute)
    0x09, 0x31,             //     Usage (Y)
    0x46, 0x6A, 0x18,       //     Physical Maximum (6250)
    0x81, 0x02,             //     Input (Data, Variable, Absolute)
    0x0B, 0x30, 0x00, 0x0D, 0x00, // Usage (Digitizer: Tip Pressure), extended
    0x26, 0xFF, 0x0F,       //     Logical Maximum (4095)
    0x75, 0x0C,             //     Report Size (12)
    0x81, 0x02,             //     Input (Data, Variable, Absolute)
    0xB4,                   //     Pop
    0x09, 0x3D,             //     Usage (X Tilt)
    0x09, 0x3E,             //     Usage (Y Tilt)
    0x15, 0xC1,             //     Logical Minimum (-63)
    0x25, 0x3F,             //     Logical Maximum (63)
    0x35, 0xA6,             //     Physical Minimum (-90)
    0x45, 0x5A,             //     Physical Maximum (90)
    0x65, 0x14,             //     Unit (degrees)
    0x55, 0x00,             //     Unit Exponent (0)
    0x75, 0x07,             //     Report Size (7)
    0x95, 0x02,             //     Report Count (2)
    0x81, 0x02,             //     Input (Data, Variable, Absolute)
    0x75, 0x06,             //     Report Size (6)
    0x95, 0x01,             //     Report Count (1)
    0x81, 0x03,             //     Input (Constant, Variable)
    0xC0,                   //   End Collection
    0xC0,                   // End Collection
};
namespace generic {
inline constexpr uint8_t kReportId = 2;
inline constexpr uint32_t kTipBit = 0, kBarrelBit = 1, kEraserBit = 2, kInvertBit = 3, kInRangeBit = 4;
inline constexpr uint32_t kXBit = 8, kYBit = 24, kXYSize = 16, kXYMax = 65535;
inline constexpr uint32_t kPressureBit = 40, kPressureSize = 12, kPressureMax = 4095;
inline constexpr uint32_t kTiltXBit = 52, kTiltYBit = 59, kTiltSize = 7;
inline constexpr int32_t kTiltLogicalMax = 63, kTiltPhysicalMax = 90;
inline constexpr std::size_t kDataBytes = 9; // 72 bits, without the ID byte
inline constexpr double kWidthInches = 10.0, kHeightInches = 6.25;
} // namespace generic

// A Wacom-style pen on the vendor page 0xFF0D, report ID 0x10: four switches and padding, 24-bit
// X and Y (vendor usages 0x130/0x131), 16-bit pressure (0..8191) and signed 8-bit tilts without a
// unit (-127..127); a pad report 0x11 of 8 buttons; feature report 2 (the mode).
inline const std::vector<uint8_t> kWacomPen = {
    0x06, 0x0D, 0xFF,       // Usage Page (0xFF0D)
    0x09, 0x01,             // Usage (vendor digitizer)
    0xA1, 0x01,             // Collection (Application)
    0x85, 0x10,             //   Report ID (16)
    0x09, 0x20,             //   Usage (stylus)
    0xA1, 0x00,             //   Collection (Physical)
    0x09, 0x42,             //     Usage (tip switch)
    0x09, 0x44,             //     Usage (barrel switch)
    0x09, 0x45,             //     Usage (eraser)
    0x09, 0x32,             //     Usage (in range)
    0x15, 0x00,             //     Logical Minimum (0)
    0x25, 0x01,             //     Logical Maximum (1)
    0x75, 0x01,             //     Report Size (1)
    0x95, 0x04,             //     Report Count (4)
    0x81, 0x02,             //     Input (Data, Variable, Absolute)
    0x95, 0x04,             //     Report Count (4)
    0x81, 0x03,             //     Input (Constant, Variable)
    0x0A, 0x30, 0x01,       //     Usage (0x0130: X)
    0x27, 0xFF, 0xFF, 0xFF, 0x00, // Logical Maximum (0xFFFFFF)
    0x75, 0x18,             //     Report Size (24)
    0x95, 0x01,             //     Report Count (1)
    0x81, 0x02,             //     Input (Data, Variable, Absolute)
    0x0A, 0x31, 0x01,       //     Usage (0x0131: Y)
    0x27, 0xFF, 0xFF, 0x9F, 0x00, // Logical Maximum (0x9FFFFF)
    0x81, 0x02,             //     Input (Data, Variable, Absolute)
    0x09, 0x30,             //     Usage (tip pressure)
    0x26, 0xFF, 0x1F,       //     Logical Maximum (8191)
    0x75, 0x10,             //     Report Size (16)
    0x81, 0x02,             //     Input (Data, Variable, Absolute)
    0x09, 0x3D,             //     Usage (X tilt)
    0x09, 0x3E,             //     Usage (Y tilt)
    0x15, 0x81,             //     Logical Minimum (-127)
    0x25, 0x7F,             //     Logical Maximum (127)
    0x75, 0x08,             //     Report Size (8)
    0x95, 0x02,             //     Report Count (2)
    0x81, 0x02,             //     Input (Data, Variable, Absolute)
    0xC0,                   //   End Collection
    0x85, 0x11,             //   Report ID (17)
    0x09, 0x39,             //   Usage (pad buttons)
    0x15, 0x00,             //   Logical Minimum (0)
    0x25, 0x01,             //   Logical Maximum (1)
    0x75, 0x01,             //   Report Size (1)
    0x95, 0x08,             //   Report Count (8)
    0x81, 0x02,             //   Input (Data, Variable, Absolute)
    0x85, 0x02,             //   Report ID (2)
    0x09, 0x03,             //   Usage (mode)
    0x26, 0xFF, 0x00,       //   Logical Maximum (255)
    0x75, 0x08,             //   Report Size (8)
    0x95, 0x01,             //   Report Count (1)
    0xB1, 0x02,             //   Feature (Data, Variable, Absolute)
    0xC0,                   // End Collection
};
namespace wacom {
inline constexpr uint8_t kReportId = 0x10, kPadReportId = 0x11, kModeReportId = 2;
inline constexpr uint32_t kTipBit = 0, kBarrelBit = 1, kEraserBit = 2, kInRangeBit = 3;
inline constexpr uint32_t kXBit = 8, kYBit = 32, kXYSize = 24, kXMax = 0xFFFFFF, kYMax = 0x9FFFFF;
inline constexpr uint32_t kPressureBit = 56, kPressureSize = 16, kPressureMax = 8191;
inline constexpr uint32_t kTiltXBit = 72, kTiltYBit = 80, kTiltSize = 8;
inline constexpr int32_t kTiltLogicalMax = 127;
inline constexpr std::size_t kDataBytes = 11;
} // namespace wacom

// A pen without report IDs: tip and in-range bits, 6 bits of padding, 12-bit X and Y straddling
// bytes (0..4095), 8-bit pressure (0..255).
inline const std::vector<uint8_t> kNoIdPen = {
    0x05, 0x0D,             // Usage Page (Digitizer)
    0x09, 0x02,             // Usage (Pen)
    0xA1, 0x01,             // Collection (Application)
    0x09, 0x42,             //   Usage (Tip Switch)
    0x09, 0x32,             //   Usage (In Range)
    0x15, 0x00,             //   Logical Minimum (0)
    0x25, 0x01,             //   Logical Maximum (1)
    0x75, 0x01,             //   Report Size (1)
    0x95, 0x02,             //   Report Count (2)
    0x81, 0x02,             //   Input (Data, Variable, Absolute)
    0x95, 0x06,             //   Report Count (6)
    0x81, 0x03,             //   Input (Constant, Variable)
    0x05, 0x01,             //   Usage Page (Generic Desktop)
    0x09, 0x30,             //   Usage (X)
    0x09, 0x31,             //   Usage (Y)
    0x26, 0xFF, 0x0F,       //   Logical Maximum (4095)
    0x75, 0x0C,             //   Report Size (12)
    0x95, 0x02,             //   Report Count (2)
    0x81, 0x02,             //   Input (Data, Variable, Absolute)
    0x05, 0x0D,             //   Usage Page (Digitizer)
    0x09, 0x30,             //   Usage (Tip Pressure)
    0x26, 0xFF, 0x00,       //   Logical Maximum (255)
    0x75, 0x08,             //   Report Size (8)
    0x95, 0x01,             //   Report Count (1)
    0x81, 0x02,             //   Input (Data, Variable, Absolute)
    0xC0,                   // End Collection
};
namespace noid {
inline constexpr uint32_t kTipBit = 0, kInRangeBit = 1, kXBit = 8, kYBit = 20, kXYSize = 12, kXYMax = 4095;
inline constexpr uint32_t kPressureBit = 32, kPressureSize = 8, kPressureMax = 255;
inline constexpr std::size_t kDataBytes = 5;
} // namespace noid

struct BitValue {
  uint32_t bitOffset;
  uint32_t bitSize;
  int64_t value; // negative values are written in two's complement over bitSize bits
};

// A raw report: the ID byte (when id != 0), then dataBytes of zeros with each value written least
// significant bit first at its offset.
inline std::vector<uint8_t> packReport(uint8_t id, std::size_t dataBytes, std::initializer_list<BitValue> values) {
  std::vector<uint8_t> data(dataBytes, 0);
  for (const BitValue& v : values) {
    const auto bits = static_cast<uint64_t>(v.value);
    for (uint32_t i = 0; i < v.bitSize; ++i) {
      const uint32_t at = v.bitOffset + i;
      if ((bits >> i) & 1u) data[at / 8] = static_cast<uint8_t>(data[at / 8] | (1u << (at % 8)));
    }
  }
  if (id != 0) data.insert(data.begin(), id);
  return data;
}

} // namespace hs::test
