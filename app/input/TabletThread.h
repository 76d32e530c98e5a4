// Reads a tablet on a thread of its own, so that no report is lost while a frame takes long: the
// kernel keeps only 64 hidraw reports (HIDRAW_BUFFER_SIZE), and a USB tablet's interrupt endpoint
// is read only while a transfer asks for it, whereas a pen reports 100 to 200 times a second. The
// window takes what has arrived once a frame.
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "TabletInput.h"

namespace hs::app::input {

class TabletThread {
public:
  // Starts reading `input` at once; `input` is this object's until stop(). An error while reading
  // is said through `log` and counts as the device lost.
  explicit TabletThread(std::unique_ptr<TabletInput> input, WarningSink log = nullptr);
  ~TabletThread();
  TabletThread(const TabletThread&) = delete;
  TabletThread& operator=(const TabletThread&) = delete;

  struct Arrived {
    std::vector<StrokeEvent> events;   // in the order the reports came
    std::optional<PenSample> latest;   // the newest sample since the last take(), hovering included
    bool connected = true;             // false once the device was lost (or a replay ended)
  };
  // The stroke events since the last call.
  Arrived take();
  bool connected() const { return mConnected.load(); }
  // What the reading thread does not change: the device's name, the pen area's width / height.
  const std::string& name() const { return mName; }
  double aspect() const { return mAspect; }

  // Stops the thread (within a few milliseconds) and gives the input back, for its recording.
  std::unique_ptr<TabletInput> stop();

private:
  void readLoop();
  void readReports();

  std::unique_ptr<TabletInput> mInput;
  WarningSink mLog;
  std::string mName;
  double mAspect;
  std::mutex mMutex;
  std::vector<StrokeEvent> mArrived; // guarded by mMutex
  std::optional<PenSample> mLatest;  // guarded by mMutex
  std::atomic<bool> mConnected{true};
  std::atomic<bool> mStop{false};
  std::thread mThread; // last: starts once everything above is set
};

} // namespace hs::app::input
