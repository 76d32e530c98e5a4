// Tablet-to-window mapping (see TabletMapping.h): the largest centred part of the tablet with the
// window's aspect ratio is stretched over the window.
#include "TabletMapping.h"

#include <algorithm>

namespace hs::app::input {

TabletMapping::TabletMapping(double tabletAspect, double windowWidth, double windowHeight, Mode mode)
    : mWidth(std::max(windowWidth, 0.0)), mHeight(std::max(windowHeight, 0.0)) {
  if (mode == Mode::Stretch || tabletAspect <= 0.0 || mWidth <= 0.0 || mHeight <= 0.0) return;
  const double windowAspect = mWidth / mHeight;
  if (tabletAspect > windowAspect) { // the tablet is wider: use a centred band of its width
    const double f = windowAspect / tabletAspect;
    mX0 = 0.5 - 0.5 * f;
    mX1 = 0.5 + 0.5 * f;
  } else { // the tablet is taller: use a centred band of its height
    const double f = tabletAspect / windowAspect;
    mY0 = 0.5 - 0.5 * f;
    mY1 = 0.5 + 0.5 * f;
  }
}

WindowPoint TabletMapping::toWindow(double x, double y) const {
  const double u = std::clamp((x - mX0) / (mX1 - mX0), 0.0, 1.0);
  const double v = std::clamp((y - mY0) / (mY1 - mY0), 0.0, 1.0);
  return {u * mWidth, v * mHeight};
}

} // namespace hs::app::input
