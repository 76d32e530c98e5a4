// Where on the window a tablet position lands. The whole window is always reachable; with
// PreserveAspect a circle drawn on the tablet stays a circle on screen, at the cost of a strip of
// the tablet (left/right or top/bottom, centred) that maps outside the window and is clamped to its
// edge.
#pragma once

namespace hs::app::input {

struct WindowPoint {
  double x = 0.0; // pixels from the left
  double y = 0.0; // pixels from the top
};

class TabletMapping {
public:
  enum class Mode { PreserveAspect, Stretch };

  // tabletAspect: the tablet area's width over height (PenReportDecoder::aspect()).
  TabletMapping(double tabletAspect, double windowWidth, double windowHeight, Mode mode = Mode::PreserveAspect);

  // x, y: 0..1 over the tablet (PenSample::x, y).
  WindowPoint toWindow(double x, double y) const;

  // The part of the tablet (0..1 coordinates) that covers the window: [x0, x1] x [y0, y1].
  double x0() const { return mX0; }
  double x1() const { return mX1; }
  double y0() const { return mY0; }
  double y1() const { return mY1; }

private:
  double mWidth, mHeight;
  double mX0 = 0.0, mX1 = 1.0, mY0 = 0.0, mY1 = 1.0;
};

} // namespace hs::app::input
