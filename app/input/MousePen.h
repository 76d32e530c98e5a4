// The mouse as a pen when no tablet is present: the left button is the tip, pressure comes from the
// panel's mouse pressure (Shift+wheel) or a modifier, and tilt from the panel's mouse tilt
// (Ctrl+wheel), so that a mouse draws closeness and fuzziness as a tablet's pressure and tilt do.
// The window holds one and reads every mouse sample's pressure and tilt from it.
#pragma once

#include "PenReport.h"

namespace hs::app::input {

struct MousePenSettings {
  float defaultPressure = 0.5f;   // left button alone, until the wheel or the panel changes it
  float shiftPressure = 0.9f;     // left button with Shift held
  float altPressure = 0.2f;       // ... with Alt held
  float wheelStep = 0.05f;        // pressure per wheel notch (Shift+wheel)
  float minPressure = 0.0f;       // the wheel keeps pressure in [minPressure, 1]
  float defaultTiltDegrees = 0.0f; // a pen held upright: the style's untilted fuzziness
  float tiltWheelStep = 5.0f;     // degrees per wheel notch (Ctrl+wheel)
};

class MousePen {
public:
  // The tilt the mouse can lean: from upright to the largest a stroke sample holds
  // (wisps[].stroke.samples[].tiltX in compute/model/ParameterRanges.h: 90 degrees).
  static float maxTiltDegrees();

  // Throws std::invalid_argument when a default is outside its range.
  explicit MousePen(MousePenSettings settings = {});

  // Turning the wheel (Shift held) changes the button-alone pressure by wheelStep per notch
  // (positive away from the user), clamped to [minPressure, 1].
  void wheelPressure(double notches);
  // The panel's slider: clamped to [0, 1]. NaN throws std::invalid_argument.
  void setPressure(float pressure);
  // The pressure the left button gives now: Shift presses hard, Alt lightly, else the set one.
  float pressure(bool shift = false, bool alt = false) const;

  // Turning the wheel (Ctrl held) leans the pen by tiltWheelStep degrees per notch, clamped to
  // [0, maxTiltDegrees()].
  void wheelTilt(double notches);
  // The panel's slider and a script's mouse-tilt event: clamped to [0, maxTiltDegrees()]. NaN
  // throws std::invalid_argument naming the mouse tilt.
  void setTilt(float degrees);
  // Degrees from vertical. The mouse's pen leans toward +x (tiltX = tilt, tiltY = 0), so the angle
  // capture reads from the two components (StrokeCapture::tiltMagnitudeDegrees) is this one.
  float tilt() const { return mTilt; }

  // A pen sample at window pixel (px, py) of a window w x h pixels; x and y are 0..1 across the
  // window, so TabletMapping's Stretch mode gives the pixel back. It carries the mouse tilt.
  PenSample sample(double px, double py, double windowWidth, double windowHeight, bool leftButton, bool shift,
                   double time) const;

private:
  MousePenSettings mSettings;
  float mPressure;
  float mTilt;
};

} // namespace hs::app::input
