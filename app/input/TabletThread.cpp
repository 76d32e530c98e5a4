#include "TabletThread.h"

#include <string>

namespace hs::app::input {

namespace {
constexpr int kReadTimeoutMs = 10; // how long a stop() may wait for the reading thread
}

TabletThread::TabletThread(std::unique_ptr<TabletInput> input, WarningSink log)
    : mInput(std::move(input)), mLog(std::move(log)), mName(mInput->device().name()),
      mAspect(mInput->decoder().aspect()),
      mThread([this] { readLoop(); }) {}

TabletThread::~TabletThread() { stop(); }

void TabletThread::readLoop() {
  try {
    readReports();
    mConnected.store(mInput->connected());
  } catch (const std::exception& e) {
    // Nothing may leave the thread: the tablet counts as lost (a stroke it had begun ends unfinished).
    logTablet(mLog, std::string("reading stopped: ") + e.what());
    mConnected.store(false);
  }
}

void TabletThread::readReports() {
  while (!mStop.load() && mInput->connected()) {
    const double before = mInput->lastSample() ? mInput->lastSample()->time : -1.0;
    std::vector<StrokeEvent> events = mInput->poll(kReadTimeoutMs);
    const std::optional<PenSample>& last = mInput->lastSample();
    const bool moved = last && last->time != before;
    if (events.empty() && !moved) continue;
    const std::lock_guard lock(mMutex);
    mArrived.insert(mArrived.end(), events.begin(), events.end());
    if (moved) mLatest = last;
  }
}

TabletThread::Arrived TabletThread::take() {
  Arrived arrived;
  // Read before taking the events: a device lost after this read still hands over its last
  // events (its stroke's end) first.
  arrived.connected = mConnected.load();
  const std::lock_guard lock(mMutex);
  arrived.events.swap(mArrived);
  arrived.latest.swap(mLatest);
  return arrived;
}

std::unique_ptr<TabletInput> TabletThread::stop() {
  mStop.store(true);
  if (mThread.joinable()) mThread.join();
  return std::move(mInput);
}

} // namespace hs::app::input
