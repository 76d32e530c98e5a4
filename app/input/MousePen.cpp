// Mouse-to-pen mapping (see MousePen.h).
#include "MousePen.h"

#include <algorithm>

namespace hs::app::input {

void MousePen::wheel(double notches) {
  const float base = mWheelPressure < 0.0f ? mSettings.defaultPressure : mWheelPressure;
  const double next = base + notches * mSettings.wheelStep;
  mWheelPressure = static_cast<float>(std::clamp(next, static_cast<double>(mSettings.minPressure), 1.0));
}

float MousePen::pressure(bool shift) const {
  if (shift) return mSettings.shiftPressure;
  return mWheelPressure < 0.0f ? mSettings.defaultPressure : mWheelPressure;
}

PenSample MousePen::sample(double px, double py, double windowWidth, double windowHeight, bool leftButton, bool shift,
                           double time) const {
  PenSample s;
  s.inRange = true;
  s.tip = leftButton;
  s.pressure = leftButton ? pressure(shift) : 0.0f;
  s.x = windowWidth > 0.0 ? std::clamp(px / windowWidth, 0.0, 1.0) : 0.0;
  s.y = windowHeight > 0.0 ? std::clamp(py / windowHeight, 0.0, 1.0) : 0.0;
  s.time = time;
  return s;
}

} // namespace hs::app::input
