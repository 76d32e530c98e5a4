// Raw tablet report streams, recorded and replayed: the report descriptor and every input report
// with its time, as they came from the device, so a session can be decoded again by the same
// parser (and the parser tested) without the tablet. File layout: docs/tablet.md.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "PenReport.h"
#include "TabletDevice.h"

namespace hs::app::input {

class RecordingError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

struct ReportRecording {
  uint16_t vendorId = 0;
  uint16_t productId = 0;
  std::vector<uint8_t> descriptor;
  std::vector<RawReport> reports;      // in the order they arrived, times non-decreasing
  std::optional<double> deviceLostAt;  // the device went away at this time, after the last report

  bool operator==(const ReportRecording&) const = default;
};

inline constexpr uint32_t kRecordingVersion = 1;

std::vector<uint8_t> encodeRecording(const ReportRecording& recording);
// `name` names the source in errors; throws RecordingError naming it and the byte offset.
ReportRecording decodeRecording(std::span<const uint8_t> bytes, const std::string& name);

// Atomic: a failed write leaves any previous file as it was.
void writeRecording(const std::filesystem::path& path, const ReportRecording& recording);
ReportRecording readRecording(const std::filesystem::path& path);

// Every sample the recording's reports decode to, through a decoder built from its descriptor.
std::vector<PenSample> replaySamples(const ReportRecording& recording, WarningSink warn = nullptr);

// A recording played back as a tablet: its reports in order (without waiting), then DeviceLost
// when the device was lost during the recording, else Ended.
class ReplayTablet final : public TabletDevice {
public:
  explicit ReplayTablet(ReportRecording recording, std::string name = "replay");

  const std::vector<uint8_t>& reportDescriptor() const override { return mRecording.descriptor; }
  ReadStatus read(RawReport& out, int timeoutMs) override;
  std::string name() const override { return mName; }
  uint16_t vendorId() const override { return mRecording.vendorId; }
  uint16_t productId() const override { return mRecording.productId; }

private:
  ReportRecording mRecording;
  std::string mName;
  std::size_t mNext = 0;
};

} // namespace hs::app::input
