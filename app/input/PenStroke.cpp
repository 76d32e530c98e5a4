// Stroke segmentation of pen samples (see PenStroke.h).
#include "PenStroke.h"

namespace hs::app::input {

namespace {

StrokeEvent endEvent(PenSample last, double time, StrokeEndReason reason) {
  last.time = time;
  return {StrokeEventKind::End, last, reason};
}

} // namespace

std::optional<StrokeEvent> PenStroke::feed(const PenSample& sample) {
  const bool down = sample.inRange && sample.tip;
  if (mActive) {
    if (down) {
      mLast = sample;
      return StrokeEvent{StrokeEventKind::Continue, sample, StrokeEndReason::None};
    }
    mActive = false;
    return endEvent(mLast, sample.time, sample.inRange ? StrokeEndReason::TipLifted : StrokeEndReason::LeftRange);
  }
  if (!down) return std::nullopt;
  mActive = true;
  mLast = sample;
  return StrokeEvent{StrokeEventKind::Begin, sample, StrokeEndReason::None};
}

std::optional<StrokeEvent> PenStroke::deviceLost(double time) {
  if (!mActive) return std::nullopt;
  mActive = false;
  return endEvent(mLast, time, StrokeEndReason::DeviceLost);
}

} // namespace hs::app::input
