// Strokes from a stream of pen samples: a stroke begins when the tip touches in range, continues
// while it stays down, and ends when the tip lifts, the pen leaves range or the device is lost, so
// that whoever draws always sees a Begin matched by exactly one End.
#pragma once

#include <optional>

#include "PenReport.h"

namespace hs::app::input {

enum class StrokeEventKind { Begin, Continue, End };
enum class StrokeEndReason { None, TipLifted, LeftRange, DeviceLost };

struct StrokeEvent {
  StrokeEventKind kind = StrokeEventKind::Begin;
  // Begin/Continue: the new sample. End: the stroke's last sample with the tip down (so a stroke
  // never ends on a zero-pressure point), with its time set to when the stroke ended.
  PenSample sample;
  StrokeEndReason reason = StrokeEndReason::None;

  bool operator==(const StrokeEvent&) const = default;
};

class PenStroke {
public:
  // The event this sample causes, if any (hovering makes none).
  std::optional<StrokeEvent> feed(const PenSample& sample);
  // The device went away (unplugged, read error): ends an open stroke at `time`.
  std::optional<StrokeEvent> deviceLost(double time);

  bool active() const { return mActive; }

private:
  bool mActive = false;
  PenSample mLast;
};

} // namespace hs::app::input
