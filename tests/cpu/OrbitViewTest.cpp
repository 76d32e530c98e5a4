// The window's orbiting view: it starts where the scene's camera looks from, turns by dragging
// within its limits and zooms within its range.
#include <gtest/gtest.h>

#include "OrbitView.h"

namespace hs::app {
namespace {

void expectNear(glm::vec3 a, glm::vec3 b, float tolerance) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

TEST(OrbitView, StartsWhereTheSceneCameraLooksFrom) {
  compute::Camera scene;
  scene.eye = {0.3f, 0.25f, 0.6f};
  scene.target = {0.0f, 0.05f, 0.02f};
  scene.fovYDegrees = 28.0f;
  const OrbitView view = OrbitView::lookingAs(scene);
  const compute::Camera c = view.camera(800, 450);
  expectNear(c.eye, scene.eye, 1e-5f);
  expectNear(c.target, scene.target, 0.0f);
  EXPECT_EQ(c.fovYDegrees, 28.0f);
  EXPECT_EQ(c.width, 800);
  EXPECT_EQ(c.height, 450);
  compute::Camera onTarget = scene;
  onTarget.eye = onTarget.target;
  EXPECT_EQ(OrbitView::lookingAs(onTarget).distance, OrbitView{}.distance) << "no direction: the default view";
}

TEST(OrbitView, DragTurnsWithinItsLimitsAndZoomStaysInRange) {
  OrbitView view;
  const float azimuth = view.azimuth;
  view.drag({10.0f, 0.0f});
  EXPECT_FLOAT_EQ(view.azimuth, azimuth - 10.0f * OrbitView::kDegreesPerPixel);
  view.drag({0.0f, 10000.0f});
  EXPECT_EQ(view.elevation, OrbitView::kSteepest);
  view.drag({0.0f, -100000.0f});
  EXPECT_EQ(view.elevation, -OrbitView::kSteepest);
  const float distance = view.distance;
  view.zoom(1.0f);
  EXPECT_FLOAT_EQ(view.distance, distance * OrbitView::kZoomPerStep);
  view.zoom(-1.0f);
  EXPECT_NEAR(view.distance, distance, 1e-6f);
  view.zoom(1000.0f);
  EXPECT_EQ(view.distance, OrbitView::kNearest);
  view.zoom(-1000.0f);
  EXPECT_EQ(view.distance, OrbitView::kFarthest);
  // Straight down is never reached: the camera keeps a defined up.
  const compute::Camera c = view.camera(640, 360);
  EXPECT_GT(glm::length(glm::cross(c.up, c.forward())), 0.5f);
}

} // namespace
} // namespace hs::app
