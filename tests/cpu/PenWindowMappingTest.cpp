// TabletMapping: the tablet onto the window with its aspect kept (the whole window reachable,
// equal pixels per tablet unit on both axes), or stretched.
#include <gtest/gtest.h>

#include "TabletMapping.h"

using namespace hs::app::input;

namespace {

// Pixels per unit of tablet width (x) and of tablet height (y), in the tablet's own aspect.
void expectSameScale(const TabletMapping& m, double tabletAspect) {
  const WindowPoint a = m.toWindow(0.5, 0.5);
  const WindowPoint b = m.toWindow(0.5 + 0.01, 0.5 + 0.01);
  const double perWidthX = (b.x - a.x) / (0.01 * tabletAspect);
  const double perWidthY = (b.y - a.y) / 0.01;
  EXPECT_NEAR(perWidthX, perWidthY, 1e-6 * perWidthY);
}

} // namespace

TEST(PenWindowMapping, WideTabletOnSquarishWindow) {
  const double aspect = 1.6, w = 800, h = 600;
  const TabletMapping m(aspect, w, h);
  const WindowPoint centre = m.toWindow(0.5, 0.5);
  EXPECT_DOUBLE_EQ(centre.x, w / 2);
  EXPECT_DOUBLE_EQ(centre.y, h / 2);
  EXPECT_EQ(m.y0(), 0.0);
  EXPECT_EQ(m.y1(), 1.0);
  EXPECT_NEAR(m.x1() - m.x0(), (w / h) / aspect, 1e-12);
  const WindowPoint corner = m.toWindow(m.x1(), 1.0);
  EXPECT_NEAR(corner.x, w, 1e-9);
  EXPECT_NEAR(corner.y, h, 1e-9);
  EXPECT_EQ(m.toWindow(0.0, 0.0).x, 0.0) << "the unused strip is clamped to the edge";
  expectSameScale(m, aspect);
}

TEST(PenWindowMapping, TallTabletOnWideWindow) {
  const double aspect = 0.75, w = 1280, h = 720;
  const TabletMapping m(aspect, w, h);
  EXPECT_EQ(m.x0(), 0.0);
  EXPECT_NEAR(m.y1() - m.y0(), aspect / (w / h), 1e-12);
  expectSameScale(m, aspect);
}

TEST(PenWindowMapping, StretchIsIdentityOverTheWindow) {
  const TabletMapping m(1.6, 800, 600, TabletMapping::Mode::Stretch);
  const WindowPoint p = m.toWindow(0.25, 0.75);
  EXPECT_DOUBLE_EQ(p.x, 200.0);
  EXPECT_DOUBLE_EQ(p.y, 450.0);
}
