#include "TabletThread.h"

namespace hs::app::input {

namespace {
constexpr int kReadTimeoutMs = 10; // how long a stop() may wait for the reading thread
}

TabletThread::TabletThread(std::unique_ptr<TabletInput> input)
    : mInput(std::move(input)), mName(mInput->device().name()), mAspect(mInput->decoder().aspect()),
      mThread([this] { readLoop(); }) {}

TabletThread::~TabletThread() { stop(); }

void TabletThread::readLoop() {
  while (!mStop.load() && mInput->connected()) {
    std::vector<StrokeEvent> events = mInput->poll(kReadTimeoutMs);
    if (events.empty()) continue;
    const std::lock_guard lock(mMutex);
    mArrived.insert(mArrived.end(), events.begin(), events.end());
  }
  mConnected.store(mInput->connected());
}

TabletThread::Arrived TabletThread::take() {
  Arrived arrived;
  // Read before taking the events: a device lost after this read still hands over its last
  // events (its stroke's end) first.
  arrived.connected = mConnected.load();
  const std::lock_guard lock(mMutex);
  arrived.events.swap(mArrived);
  return arrived;
}

std::unique_ptr<TabletInput> TabletThread::stop() {
  mStop.store(true);
  if (mThread.joinable()) mThread.join();
  return std::move(mInput);
}

} // namespace hs::app::input
