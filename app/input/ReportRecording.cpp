// The recording file (little-endian throughout):
//   "HSHIDREC" | u32 version | u16 vendor | u16 product | u32 descriptor length | descriptor bytes
//   then records: u8 kind, f64 time; kind 1 (report): u16 length, report bytes; kind 2: device lost
//   (the last record).
#include "ReportRecording.h"

#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>

#include "AtomicFile.h"

namespace hs::app::input {

namespace {

constexpr char kMagic[8] = {'H', 'S', 'H', 'I', 'D', 'R', 'E', 'C'};
constexpr uint8_t kRecordReport = 1;
constexpr uint8_t kRecordDeviceLost = 2;
constexpr std::size_t kMaxDescriptor = 65535;
constexpr std::size_t kMaxReport = 65535;

class Writer {
public:
  void bytes(std::span<const uint8_t> b) { mOut.insert(mOut.end(), b.begin(), b.end()); }
  void u8(uint8_t v) { mOut.push_back(v); }
  void u16(uint16_t v) { le(v, 2); }
  void u32(uint32_t v) { le(v, 4); }
  void f64(double v) { le(std::bit_cast<uint64_t>(v), 8); }
  std::vector<uint8_t> take() { return std::move(mOut); }

private:
  void le(uint64_t v, int n) {
    for (int i = 0; i < n; ++i) mOut.push_back(static_cast<uint8_t>(v >> (8 * i)));
  }
  std::vector<uint8_t> mOut;
};

class Reader {
public:
  Reader(std::span<const uint8_t> bytes, const std::string& name) : mBytes(bytes), mName(name) {}

  std::size_t offset() const { return mPos; }
  bool atEnd() const { return mPos == mBytes.size(); }
  [[noreturn]] void fail(std::size_t at, const std::string& what) const {
    throw RecordingError(mName + ", byte " + std::to_string(at) + ": " + what);
  }
  std::span<const uint8_t> take(std::size_t n, const char* what) {
    if (mBytes.size() - mPos < n)
      fail(mPos, std::string(what) + " truncated (needs " + std::to_string(n) + " bytes, " +
                     std::to_string(mBytes.size() - mPos) + " left)");
    const auto out = mBytes.subspan(mPos, n);
    mPos += n;
    return out;
  }
  uint64_t le(std::size_t n, const char* what) {
    const auto b = take(n, what);
    uint64_t v = 0;
    for (std::size_t i = 0; i < n; ++i) v |= static_cast<uint64_t>(b[i]) << (8 * i);
    return v;
  }

private:
  std::span<const uint8_t> mBytes;
  const std::string& mName;
  std::size_t mPos = 0;
};

} // namespace

std::vector<uint8_t> encodeRecording(const ReportRecording& r) {
  if (r.descriptor.size() > kMaxDescriptor)
    throw RecordingError("recording: descriptor of " + std::to_string(r.descriptor.size()) + " bytes (at most " +
                         std::to_string(kMaxDescriptor) + ")");
  Writer w;
  w.bytes({reinterpret_cast<const uint8_t*>(kMagic), sizeof kMagic});
  w.u32(kRecordingVersion);
  w.u16(r.vendorId);
  w.u16(r.productId);
  w.u32(static_cast<uint32_t>(r.descriptor.size()));
  w.bytes(r.descriptor);
  for (std::size_t i = 0; i < r.reports.size(); ++i) {
    const RawReport& report = r.reports[i];
    if (report.bytes.size() > kMaxReport)
      throw RecordingError("recording: report " + std::to_string(i) + " of " + std::to_string(report.bytes.size()) +
                           " bytes (at most " + std::to_string(kMaxReport) + ")");
    w.u8(kRecordReport);
    w.f64(report.time);
    w.u16(static_cast<uint16_t>(report.bytes.size()));
    w.bytes(report.bytes);
  }
  if (r.deviceLostAt) {
    w.u8(kRecordDeviceLost);
    w.f64(*r.deviceLostAt);
  }
  return w.take();
}

ReportRecording decodeRecording(std::span<const uint8_t> bytes, const std::string& name) {
  Reader in(bytes, name);
  const auto magic = in.take(sizeof kMagic, "header");
  if (std::memcmp(magic.data(), kMagic, sizeof kMagic) != 0) in.fail(0, "not a hairsketch report recording (no HSHIDREC)");
  const std::size_t versionAt = in.offset();
  const auto version = static_cast<uint32_t>(in.le(4, "version"));
  if (version != kRecordingVersion)
    in.fail(versionAt, "version " + std::to_string(version) + " (this build reads " + std::to_string(kRecordingVersion) + ")");
  ReportRecording r;
  r.vendorId = static_cast<uint16_t>(in.le(2, "vendor ID"));
  r.productId = static_cast<uint16_t>(in.le(2, "product ID"));
  const std::size_t lengthAt = in.offset();
  const auto descriptorLength = static_cast<std::size_t>(in.le(4, "descriptor length"));
  if (descriptorLength > kMaxDescriptor)
    in.fail(lengthAt, "descriptor length " + std::to_string(descriptorLength) + " (at most " + std::to_string(kMaxDescriptor) + ")");
  const auto descriptor = in.take(descriptorLength, "descriptor");
  r.descriptor.assign(descriptor.begin(), descriptor.end());

  double lastTime = -INFINITY;
  while (!in.atEnd()) {
    const std::size_t recordAt = in.offset();
    if (r.deviceLostAt) in.fail(recordAt, "record after the device-lost record");
    const auto kind = static_cast<uint8_t>(in.le(1, "record kind"));
    const double time = std::bit_cast<double>(in.le(8, "record time"));
    if (!std::isfinite(time) || time < lastTime)
      in.fail(recordAt, "record time " + std::to_string(time) + " (expected finite and not before the previous record)");
    lastTime = time;
    if (kind == kRecordReport) {
      const auto length = static_cast<std::size_t>(in.le(2, "report length"));
      const auto report = in.take(length, "report");
      r.reports.push_back({time, {report.begin(), report.end()}});
    } else if (kind == kRecordDeviceLost) {
      r.deviceLostAt = time;
    } else {
      in.fail(recordAt, "record kind " + std::to_string(kind) + " (expected 1 = report or 2 = device lost)");
    }
  }
  return r;
}

void writeRecording(const std::filesystem::path& path, const ReportRecording& recording) {
  const std::vector<uint8_t> bytes = encodeRecording(recording);
  compute::writeFileAtomically(path, std::as_bytes(std::span(bytes)));
}

ReportRecording readRecording(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw RecordingError(path.string() + ": cannot open for reading");
  const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  if (file.bad()) throw RecordingError(path.string() + ": read failed");
  return decodeRecording(bytes, path.string());
}

std::vector<PenSample> replaySamples(const ReportRecording& recording, WarningSink warn) {
  PenReportDecoder decoder(parseHidDescriptor(recording.descriptor), std::move(warn));
  std::vector<PenSample> samples;
  for (const RawReport& report : recording.reports)
    if (auto s = decoder.decode(report.bytes, report.time)) samples.push_back(*s);
  return samples;
}

ReplayTablet::ReplayTablet(ReportRecording recording, std::string name)
    : mRecording(std::move(recording)), mName(std::move(name)) {}

ReadStatus ReplayTablet::read(RawReport& out, int /*timeoutMs*/) {
  if (mNext < mRecording.reports.size()) {
    out = mRecording.reports[mNext++];
    return ReadStatus::Report;
  }
  return mRecording.deviceLostAt ? ReadStatus::DeviceLost : ReadStatus::Ended;
}

} // namespace hs::app::input
