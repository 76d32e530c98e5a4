// A source of raw HID input reports from a pen tablet: a USB device claimed through libusb, a
// Linux hidraw node, or a recording being replayed. Every source hands out its report descriptor
// and its reports as they came, so one parser (HidDescriptor, PenReport) serves them all.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "HidDescriptor.h"
#include "PenReport.h"

namespace hs::app::input {

class TabletError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

struct RawReport {
  double time = 0.0; // seconds since the source was opened
  std::vector<uint8_t> bytes;

  bool operator==(const RawReport&) const = default;
};

enum class ReadStatus {
  Report,     // `out` holds a report
  Timeout,    // nothing arrived in time; read again
  DeviceLost, // unplugged or failed; every later read says the same
  Ended,      // a replayed recording has no more reports
};

class TabletDevice {
public:
  virtual ~TabletDevice() = default;
  TabletDevice() = default;
  TabletDevice(const TabletDevice&) = delete;
  TabletDevice& operator=(const TabletDevice&) = delete;

  virtual const std::vector<uint8_t>& reportDescriptor() const = 0;
  // Waits up to timeoutMs milliseconds for one input report.
  virtual ReadStatus read(RawReport& out, int timeoutMs) = 0;
  virtual std::string name() const = 0;
  virtual uint16_t vendorId() const = 0;
  virtual uint16_t productId() const = 0;
};

struct TabletOptions {
  std::optional<uint16_t> vendorId;  // only devices of this vendor
  std::optional<uint16_t> productId; // only devices of this product
  // Ask tablets that need it for their full report (Wacom: pressure and tilt instead of the
  // mouse-compatible report); when a device refuses, its reports are read as they come.
  bool fullReportingMode = true;
  WarningSink log; // messages about device choice and mode; nullptr writes to stderr
};

inline constexpr uint16_t kVendorWacom = 0x056A;

// The feature report that switches a tablet into full reporting, or nothing when the device needs
// none: for Wacom tablets whose descriptor declares feature report 2, that report with mode 2
// (the vendor's tablet mode) in its first data byte, zero-padded to the declared length.
std::optional<std::vector<uint8_t>> fullReportingRequest(uint16_t vendorId, const HidDescriptor& descriptor);

enum class ModeSwitch { NotNeeded, Switched, Refused };

// Sends fullReportingRequest() through `sendFeature` (which returns an error text, or nothing on
// success) and says what happened through `log`. A refusal is not an error: the device keeps its
// current mode and its reports are decoded from the descriptor as they are.
ModeSwitch switchToFullReporting(
    uint16_t vendorId, const HidDescriptor& descriptor,
    const std::function<std::optional<std::string>(std::span<const uint8_t>)>& sendFeature, const WarningSink& log);

// The first USB HID interface whose report descriptor has a pen, claimed through libusb (the
// kernel driver is detached while hairsketch holds it and re-attached when the device is closed,
// also after errors). Throws TabletError listing every HID interface seen and why it was passed
// over (no permission, no pen in its descriptor, ...).
std::unique_ptr<TabletDevice> openUsbTablet(const TabletOptions& options);

// A hidraw node (/dev/hidrawN); the kernel driver stays attached. Throws TabletError naming the
// node when it cannot be opened or its descriptor has no pen.
std::unique_ptr<TabletDevice> openHidrawTablet(const std::filesystem::path& node, const TabletOptions& options);

// The first /dev/hidraw* node with a pen; throws TabletError listing each node and why it was
// passed over.
std::unique_ptr<TabletDevice> openFirstHidrawTablet(const TabletOptions& options);

// Writes `message` to the sink, or to stderr when there is none.
void logTablet(const WarningSink& log, const std::string& message);

} // namespace hs::app::input
