// A tablet as the program sees it: a device (USB, hidraw or a replay), its decoder, stroke
// segmentation and, when asked, a recording of every raw report. poll() is called from the input
// loop (or an input thread that owns this object) and returns the stroke events of one report.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "PenStroke.h"
#include "ReportRecording.h"
#include "TabletDevice.h"

namespace hs::app::input {

class TabletInput {
public:
  // Parses the device's descriptor; throws HidDescriptorError or std::runtime_error (no pen).
  explicit TabletInput(std::unique_ptr<TabletDevice> device, WarningSink warn = nullptr);

  // Waits up to timeoutMs for one report. When the device is lost (or a replay ends), an open
  // stroke ends at the last report's time and connected() turns false.
  std::vector<StrokeEvent> poll(int timeoutMs);

  bool connected() const { return mConnected; }
  // The latest sample, hovering included (for the cursor).
  const std::optional<PenSample>& lastSample() const { return mLast; }
  const PenReportDecoder& decoder() const { return mDecoder; }
  const TabletDevice& device() const { return *mDevice; }

  void startRecording();
  // The reports since startRecording(), with the descriptor and device IDs.
  ReportRecording stopRecording();
  bool recording() const { return mRecording.has_value(); }

private:
  std::unique_ptr<TabletDevice> mDevice;
  PenReportDecoder mDecoder;
  PenStroke mStroke;
  std::optional<PenSample> mLast;
  std::optional<ReportRecording> mRecording;
  double mLastTime = 0.0;
  bool mConnected = true;
};

// The pen input a window's --tablet names: "auto" (the first hidraw tablet with a pen, or nothing
// when there is none or it cannot be used: the mouse draws, and `log` says why), "hidraw",
// "hidraw:/dev/hidrawN", "usb" (libusb), "replay:FILE.hsrec" (a recording), or "none" (nothing).
// Throws std::invalid_argument for another name; for a named source that cannot be opened, the
// source's error (TabletError, RecordingError, HidDescriptorError) or TabletError when it has no
// tablet.
std::unique_ptr<TabletInput> openTabletInput(const std::string& spec, const WarningSink& log);

} // namespace hs::app::input
