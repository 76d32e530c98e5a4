// The mouse as a pen when no tablet is present: the left button is the tip, pressure comes from a
// modifier or the wheel, tilt is 0 (so wisps are as tidy as the style's minimum fuzziness).
#pragma once

#include "PenReport.h"

namespace hs::app::input {

struct MousePenSettings {
  float defaultPressure = 0.5f; // left button alone
  float shiftPressure = 1.0f;   // left button with Shift held
  float wheelStep = 0.05f;      // pressure per wheel notch
  float minPressure = 0.05f;    // the wheel never takes pressure below this (a stroke needs some)
};

class MousePen {
public:
  explicit MousePen(MousePenSettings settings = {}) : mSettings(settings) {}

  // Turning the wheel sets the button-alone pressure, from the default in steps of wheelStep per
  // notch (positive away from the user), clamped to [minPressure, 1].
  void wheel(double notches);
  // The pressure the left button gives now.
  float pressure(bool shift) const;

  // A pen sample at window pixel (px, py) of a window w x h pixels; x and y are 0..1 across the
  // window, so TabletMapping's Stretch mode gives the pixel back.
  PenSample sample(double px, double py, double windowWidth, double windowHeight, bool leftButton, bool shift,
                   double time) const;

private:
  MousePenSettings mSettings;
  float mWheelPressure = -1.0f; // < 0: the wheel has not been turned
};

} // namespace hs::app::input
