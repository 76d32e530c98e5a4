#include "FrameBudget.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace hs::app {

FrameBudget::FrameBudget(double fps) {
  if (!(fps > 0.0 && fps <= 1000.0))
    throw std::invalid_argument("--fps: expected a frame rate in (0, 1000], got " + std::to_string(fps));
  mTargetMs = 1000.0 / fps;
}

float FrameBudget::next(float level, double frameMs, bool moving) const {
  level = std::clamp(level, kLowest, 1.0f);
  if (!moving) return std::min(1.0f, 2.0f * level);
  if (!(frameMs > 0.0)) return level;
  // A frame's time is mostly proportional to the strands drawn: aim a tenth under the target.
  const double ratio = 0.9 * mTargetMs / frameMs;
  double factor = 1.0;
  if (frameMs > mTargetMs) factor = std::max(ratio, 0.25);                // over: down at once
  else if (frameMs < 0.75 * mTargetMs) factor = std::min(ratio, 1.25);    // time to spare: up gently
  return std::clamp(static_cast<float>(level * factor), kLowest, 1.0f);
}

} // namespace hs::app
