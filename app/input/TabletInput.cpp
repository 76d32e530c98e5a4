// Device -> decoder -> strokes, with the raw reports optionally kept for a recording.
#include "TabletInput.h"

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

} // namespace hs::app::input
