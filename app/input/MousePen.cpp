// Mouse-to-pen mapping (see MousePen.h).
#include "MousePen.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "ParameterRanges.h"

namespace hs::app::input {

namespace {

constexpr compute::ParameterRange kSampleTilt = compute::parameterRange("wisps[].stroke.samples[].tiltX");

void checkNumber(const char* what, float v) {
  if (std::isnan(v)) throw std::invalid_argument(std::string(what) + ": expected a number, got NaN");
}

} // namespace

float MousePen::maxTiltDegrees() { return static_cast<float>(kSampleTilt.hi); }

MousePen::MousePen(MousePenSettings settings)
    : mSettings(settings), mPressure(settings.defaultPressure), mTilt(settings.defaultTiltDegrees) {
  if (!(mPressure >= 0.0f && mPressure <= 1.0f))
    throw std::invalid_argument("mouse pen: defaultPressure: expected a number in [0,1]");
  if (!(mTilt >= 0.0f && mTilt <= maxTiltDegrees()))
    throw std::invalid_argument("mouse pen: defaultTiltDegrees: expected a number in [0," +
                                compute::ParameterRange::formatBound(kSampleTilt.hi) + "]");
}

void MousePen::wheelPressure(double notches) {
  const double next = mPressure + notches * mSettings.wheelStep;
  mPressure = static_cast<float>(std::clamp(next, static_cast<double>(mSettings.minPressure), 1.0));
}

void MousePen::setPressure(float pressure) {
  checkNumber("mouse pressure", pressure);
  mPressure = std::clamp(pressure, 0.0f, 1.0f);
}

float MousePen::pressure(bool shift, bool alt) const {
  if (shift) return mSettings.shiftPressure;
  if (alt) return mSettings.altPressure;
  return mPressure;
}

void MousePen::wheelTilt(double notches) {
  const double next = mTilt + notches * mSettings.tiltWheelStep;
  mTilt = static_cast<float>(std::clamp(next, 0.0, static_cast<double>(maxTiltDegrees())));
}

void MousePen::setTilt(float degrees) {
  checkNumber("mouse tilt", degrees);
  mTilt = std::clamp(degrees, 0.0f, maxTiltDegrees());
}

PenSample MousePen::sample(double px, double py, double windowWidth, double windowHeight, bool leftButton, bool shift,
                           double time) const {
  PenSample s;
  s.inRange = true;
  s.tip = leftButton;
  s.pressure = leftButton ? pressure(shift) : 0.0f;
  s.tiltX = mTilt;
  s.tiltY = 0.0f;
  s.x = windowWidth > 0.0 ? std::clamp(px / windowWidth, 0.0, 1.0) : 0.0;
  s.y = windowHeight > 0.0 ? std::clamp(py / windowHeight, 0.0, 1.0) : 0.0;
  s.time = time;
  return s;
}

} // namespace hs::app::input
