// Pen input -> wisp style curves (§3.3). Total functions: any float in gives a value in the output
// range, because tablet drivers do send odd values and a wisp must never get a NaN style.
#include "StyleMapping.h"

#include <algorithm>
#include <cmath>

namespace hs::compute {

float StyleCurve::operator()(float x) const {
  // A NaN reading (a driver glitch) counts as the bottom of the input range.
  if (std::isnan(x)) x = inputMin;
  float t = 0.0f;
  if (inputMax == inputMin) {
    // A zero-width input range is a step at inputMin.
    t = x > inputMin ? 1.0f : 0.0f;
  } else {
    t = std::clamp((x - inputMin) / (inputMax - inputMin), 0.0f, 1.0f);
  }
  // Return the top exactly: outputMin + (outputMax - outputMin) can differ from it by rounding.
  if (t >= 1.0f) return outputMax;
  return outputMin + (outputMax - outputMin) * std::pow(t, gamma);
}

} // namespace hs::compute
