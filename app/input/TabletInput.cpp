// Device -> decoder -> strokes, with the raw reports optionally kept for a recording.
#include "TabletInput.h"

#include <stdexcept>
#include <string>

namespace hs::app::input {

TabletInput::TabletInput(std::unique_ptr<TabletDevice> device, WarningSink warn)
    : mDevice(std::move(device)), mDecoder(parseHidDescriptor(mDevice->reportDescriptor()), std::move(warn)) {}

std::vector<StrokeEvent> TabletInput::poll(int timeoutMs) {
  std::vector<StrokeEvent> events;
  if (!mConnected) return events;
  RawReport report;
  switch (mDevice->read(report, timeoutMs)) {
  case ReadStatus::Timeout: break;
  case ReadStatus::Report: {
    mLastTime = report.time;
    if (mRecording) mRecording->reports.push_back(report);
    if (const auto sample = mDecoder.decode(report.bytes, report.time)) {
      mLast = sample;
      if (auto e = mStroke.feed(*sample)) events.push_back(*e);
    }
    break;
  }
  case ReadStatus::DeviceLost:
    if (mRecording) mRecording->deviceLostAt = mLastTime;
    [[fallthrough]];
  case ReadStatus::Ended:
    mConnected = false;
    if (auto e = mStroke.deviceLost(mLastTime)) events.push_back(*e);
    mLast.reset();
    break;
  }
  return events;
}

void TabletInput::startRecording() {
  ReportRecording r;
  r.vendorId = mDevice->vendorId();
  r.productId = mDevice->productId();
  r.descriptor = mDevice->reportDescriptor();
  mRecording = std::move(r);
}

ReportRecording TabletInput::stopRecording() {
  ReportRecording r = mRecording ? std::move(*mRecording) : ReportRecording{};
  mRecording.reset();
  return r;
}

std::unique_ptr<TabletInput> openTabletInput(const std::string& spec, const WarningSink& log) {
  if (spec == "none") return nullptr;
  TabletOptions options;
  options.log = log;
  const bool automatic = spec == "auto";
  try {
    std::unique_ptr<TabletDevice> device;
    if (spec.rfind("replay:", 0) == 0)
      device = std::make_unique<ReplayTablet>(readRecording(spec.substr(7)), spec.substr(7));
    else if (spec == "usb")
      device = openUsbTablet(options);
    else if (spec.rfind("hidraw:", 0) == 0)
      device = openHidrawTablet(spec.substr(7), options);
    else if (spec == "hidraw" || automatic)
      device = openFirstHidrawTablet(options);
    else
      throw std::invalid_argument("--tablet: expected auto, hidraw, hidraw:PATH, usb, replay:FILE or none, got \"" +
                                  spec + "\"");
    if (!device) {
      if (!automatic) throw TabletError("--tablet " + spec + ": no tablet found");
      return nullptr;
    }
    return std::make_unique<TabletInput>(std::move(device), log);
  } catch (const std::invalid_argument&) {
    throw;
  } catch (const std::exception& e) {
    if (!automatic) throw;
    logTablet(log, std::string("none usable (") + e.what() + "); the mouse draws");
    return nullptr;
  }
}

} // namespace hs::app::input
