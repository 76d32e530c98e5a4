// ReportRecording: record -> file -> replay gives the samples of the live decode, bit for bit;
// damaged files fail naming the file and the byte offset.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <thread>

#include "HidTestDescriptors.h"
#include "ReportRecording.h"
#include "TabletInput.h"
#include "TabletThread.h"

using namespace hs::app::input;
using namespace hs::test;

namespace {

ReportRecording wacomSession() {
  using namespace wacom;
  ReportRecording r;
  r.vendorId = kVendorWacom;
  r.productId = 0x0357;
  r.descriptor = kWacomPen;
  for (int i = 0; i < 20; ++i) {
    const bool tip = i >= 3 && i < 15;
    r.reports.push_back(
        {0.004 * i, packReport(kReportId, kDataBytes,
                               {{kTipBit, 1, tip}, {kInRangeBit, 1, i < 18}, {kXBit, kXYSize, 1000 * i + 17},
                                {kYBit, kXYSize, 0x9FFFFF - 999 * i}, {kPressureBit, kPressureSize, tip ? 300 * i : 0},
                                {kTiltXBit, kTiltSize, i - 10}, {kTiltYBit, kTiltSize, 2 * i - 30}})});
  }
  r.reports.push_back({0.09, packReport(kPadReportId, 1, {{0, 8, 1}})});
  r.deviceLostAt = 0.1;
  return r;
}

std::filesystem::path tempPath(const char* name) {
  const auto dir = std::filesystem::temp_directory_path() / "hairsketch-recording-test";
  std::filesystem::create_directories(dir);
  return dir / name;
}

std::string decodeError(const std::vector<uint8_t>& bytes) {
  try {
    decodeRecording(bytes, "test.hsrec");
  } catch (const RecordingError& e) {
    return e.what();
  }
  return "";
}

} // namespace

TEST(ReportRecording, EncodeDecodeRoundTrip) {
  const ReportRecording r = wacomSession();
  EXPECT_EQ(decodeRecording(encodeRecording(r), "memory"), r);
  ReportRecording empty;
  EXPECT_EQ(decodeRecording(encodeRecording(empty), "memory"), empty);
}

TEST(ReportRecording, FileReplayGivesTheLiveSamples) {
  const ReportRecording r = wacomSession();
  PenReportDecoder live(parseHidDescriptor(r.descriptor));
  std::vector<PenSample> expected;
  for (const RawReport& report : r.reports)
    if (auto s = live.decode(report.bytes, report.time)) expected.push_back(*s);
  ASSERT_EQ(expected.size(), r.reports.size() - 1) << "the pad report is no sample";

  const auto path = tempPath("session.hsrec");
  writeRecording(path, r);
  const ReportRecording back = readRecording(path);
  EXPECT_EQ(back, r);
  EXPECT_EQ(replaySamples(back), expected);
  std::filesystem::remove(path);
}

TEST(ReportRecording, TabletInputRecordsWhatItReads) {
  const ReportRecording source = wacomSession();
  TabletInput input(std::make_unique<ReplayTablet>(source));
  input.startRecording();
  while (input.connected()) input.poll(0);
  const ReportRecording recorded = input.stopRecording();
  EXPECT_EQ(recorded.descriptor, source.descriptor);
  EXPECT_EQ(recorded.vendorId, source.vendorId);
  EXPECT_EQ(recorded.reports, source.reports);
  ASSERT_TRUE(recorded.deviceLostAt);
  EXPECT_EQ(*recorded.deviceLostAt, source.reports.back().time) << "lost after the last report read";
  EXPECT_EQ(replaySamples(recorded), replaySamples(source));
}

// The window reads the tablet through a thread of its own: every stroke event arrives, in order,
// the loss of the device only after the last of them, and the input comes back for its recording.
TEST(TabletThread, HandsOverEveryEventInOrderThenTheLoss) {
  const ReportRecording source = wacomSession();
  TabletInput direct(std::make_unique<ReplayTablet>(source));
  std::vector<StrokeEvent> expected;
  while (direct.connected()) {
    const auto events = direct.poll(0);
    expected.insert(expected.end(), events.begin(), events.end());
  }
  ASSERT_GE(expected.size(), 3u);

  auto input = std::make_unique<TabletInput>(std::make_unique<ReplayTablet>(source));
  input->startRecording();
  TabletThread thread(std::move(input));
  EXPECT_EQ(thread.name(), "replay");
  std::vector<StrokeEvent> got;
  std::optional<PenSample> latest;
  bool connected = true;
  for (int i = 0; i < 5000 && connected; ++i) {
    TabletThread::Arrived arrived = thread.take();
    if (arrived.latest) latest = arrived.latest;
    got.insert(got.end(), arrived.events.begin(), arrived.events.end());
    connected = arrived.connected;
    if (connected) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  EXPECT_FALSE(connected);
  EXPECT_FALSE(thread.connected());
  EXPECT_EQ(got, expected);
  ASSERT_TRUE(latest);
  EXPECT_EQ(*latest, replaySamples(source).back()) << "the newest sample, for the pen's cursor";
  EXPECT_TRUE(thread.take().events.empty());
  const std::unique_ptr<TabletInput> back = thread.stop();
  ASSERT_TRUE(back);
  EXPECT_EQ(back->stopRecording().reports, source.reports);
}

TEST(TabletThread, StopsWhileTheDeviceIsQuiet) {
  // A device that never reports and is never lost (a replay would end at once).
  struct Silent final : TabletDevice {
    const std::vector<uint8_t>& reportDescriptor() const override { return descriptor; }
    ReadStatus read(RawReport&, int timeoutMs) override {
      std::this_thread::sleep_for(std::chrono::milliseconds(timeoutMs));
      return ReadStatus::Timeout;
    }
    std::string name() const override { return "silent"; }
    uint16_t vendorId() const override { return 0; }
    uint16_t productId() const override { return 0; }
    std::vector<uint8_t> descriptor = wacomSession().descriptor;
  };
  TabletThread thread(std::make_unique<TabletInput>(std::make_unique<Silent>()));
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  const TabletThread::Arrived arrived = thread.take();
  EXPECT_TRUE(arrived.connected);
  EXPECT_TRUE(arrived.events.empty());
  EXPECT_TRUE(thread.stop()); // returns: the thread saw the stop between two reads
  EXPECT_FALSE(thread.stop()) << "the input was given back once";
}

// The window's --tablet: a recording replays, "none" and an "auto" with no tablet give the mouse
// (saying why), a bad name or a named source that cannot be opened is an error naming it.
TEST(TabletInput, OpensWhatTheTabletOptionNames) {
  const auto path = tempPath("open.hsrec");
  writeRecording(path, wacomSession());
  std::vector<std::string> said;
  const WarningSink log = [&](const std::string& m) { said.push_back(m); };
  const auto replay = openTabletInput("replay:" + path.string(), log);
  ASSERT_TRUE(replay);
  EXPECT_EQ(replay->device().name(), path.string());
  EXPECT_FALSE(openTabletInput("none", log));
  EXPECT_THROW(openTabletInput("wacom", log), std::invalid_argument);
  EXPECT_THROW(openTabletInput("replay:" + (path.parent_path() / "missing.hsrec").string(), log), RecordingError);
  EXPECT_THROW(openTabletInput("hidraw:/nonexistent/hidraw9", log), TabletError);
  if (!std::filesystem::exists("/dev/hidraw0")) {
    said.clear();
    EXPECT_FALSE(openTabletInput("auto", log)) << "no hidraw node here: the mouse draws";
    ASSERT_FALSE(said.empty());
    EXPECT_NE(said.back().find("the mouse draws"), std::string::npos) << said.back();
  }
  std::filesystem::remove(path);
}

TEST(ReportRecording, TruncatedFileNamesOffset) {
  const std::vector<uint8_t> bytes = encodeRecording(wacomSession());
  const std::size_t headerAndDescriptor = 20 + kWacomPen.size();
  // Cut inside the first report record: after its kind, time and length fields.
  std::vector<uint8_t> cut(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(headerAndDescriptor + 1 + 8 + 2 + 3));
  const std::string message = decodeError(cut);
  EXPECT_NE(message.find("test.hsrec, byte " + std::to_string(headerAndDescriptor + 11)), std::string::npos) << message;
  EXPECT_NE(message.find("report truncated"), std::string::npos) << message;

  std::vector<uint8_t> header(bytes.begin(), bytes.begin() + 10);
  EXPECT_NE(decodeError(header).find("byte 8"), std::string::npos) << decodeError(header);
}

TEST(ReportRecording, BadHeaderAndRecords) {
  std::vector<uint8_t> bytes = encodeRecording(wacomSession());
  std::vector<uint8_t> magic = bytes;
  magic[0] = 'X';
  EXPECT_NE(decodeError(magic).find("byte 0"), std::string::npos);
  std::vector<uint8_t> version = bytes;
  version[8] = 9;
  EXPECT_NE(decodeError(version).find("version 9"), std::string::npos) << decodeError(version);
  std::vector<uint8_t> kind = bytes;
  const std::size_t firstRecord = 20 + kWacomPen.size();
  kind[firstRecord] = 7;
  const std::string kindError = decodeError(kind);
  EXPECT_NE(kindError.find("byte " + std::to_string(firstRecord)), std::string::npos) << kindError;
  EXPECT_NE(kindError.find("record kind 7"), std::string::npos) << kindError;
  std::vector<uint8_t> afterLoss = bytes;
  afterLoss.insert(afterLoss.end(), {1, 0, 0, 0, 0, 0, 0, 0, 0x40, 0, 0}); // a report after the loss
  EXPECT_NE(decodeError(afterLoss).find("after the device-lost record"), std::string::npos);
}

TEST(ReportRecording, MissingFileNamesPath) {
  const auto path = tempPath("absent.hsrec");
  std::filesystem::remove(path);
  try {
    readRecording(path);
    FAIL() << "read a file that is not there";
  } catch (const RecordingError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
}
