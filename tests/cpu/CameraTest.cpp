// Camera: pixel rays and projection must be exact inverses, since capture lifts pixels with one and
// the renderer draws with the other.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/glm.hpp>

#include "Camera.h"

using hs::compute::Camera;
using hs::compute::orbitCamera;

namespace {

Camera sampleCamera() {
  Camera c;
  c.eye = {0.3f, 0.25f, 0.6f};
  c.target = {0.0f, 0.05f, 0.0f};
  c.width = 1280;
  c.height = 720;
  return c;
}

} // namespace

TEST(Camera, ProjectInvertsRayThroughPixel) {
  const Camera c = sampleCamera();
  const glm::vec2 pixels[] = {{0.5f, 0.5f}, {640.0f, 360.0f}, {1279.5f, 719.5f}, {100.0f, 600.0f},
                              {1000.25f, 20.75f}};
  for (glm::vec2 px : pixels) {
    const auto ray = c.rayThroughPixel(px);
    EXPECT_NEAR(glm::length(ray.direction), 1.0f, 1e-5f);
    for (float t : {0.05f, 0.7f, 3.0f}) {
      const glm::vec2 back = c.project(ray.origin + t * ray.direction);
      EXPECT_NEAR(back.x, px.x, 2e-3f) << "pixel (" << px.x << ", " << px.y << ") t " << t;
      EXPECT_NEAR(back.y, px.y, 2e-3f) << "pixel (" << px.x << ", " << px.y << ") t " << t;
    }
  }
}

TEST(Camera, CentrePixelLooksForward) {
  const Camera c = sampleCamera();
  const auto ray = c.rayThroughPixel({640.0f, 360.0f});
  EXPECT_NEAR(glm::dot(ray.direction, c.forward()), 1.0f, 1e-6f);
  EXPECT_EQ(ray.origin, c.eye);
}

TEST(Camera, PointAboveTargetProjectsHigherOnScreen) {
  const Camera c = sampleCamera();
  const glm::vec2 centre = c.project(c.target);
  const glm::vec2 above = c.project(c.target + glm::vec3(0.0f, 0.05f, 0.0f));
  EXPECT_NEAR(centre.x, 640.0f, 1e-3f);
  EXPECT_NEAR(centre.y, 360.0f, 1e-3f);
  EXPECT_LT(above.y, centre.y);
}

TEST(Camera, MatricesAgreeWithProject) {
  // The Vulkan projection (clip y down, depth [0,1]) maps a world point to the same pixel.
  const Camera c = sampleCamera();
  const glm::vec3 points[] = {{0.02f, 0.1f, 0.05f}, {-0.1f, -0.05f, 0.1f}, {0.0f, 0.05f, 0.0f}};
  for (glm::vec3 p : points) {
    const glm::vec4 clip = c.viewProjection() * glm::vec4(p, 1.0f);
    const glm::vec3 ndc = glm::vec3(clip) / clip.w;
    const glm::vec2 pixel{(ndc.x + 1.0f) * 0.5f * 1280.0f, (ndc.y + 1.0f) * 0.5f * 720.0f};
    const glm::vec2 projected = c.project(p);
    EXPECT_NEAR(pixel.x, projected.x, 1e-2f);
    EXPECT_NEAR(pixel.y, projected.y, 1e-2f);
    EXPECT_GT(ndc.z, 0.0f);
    EXPECT_LT(ndc.z, 1.0f);
    EXPECT_NEAR(-(c.view() * glm::vec4(p, 1.0f)).z, c.viewDepth(p), 1e-5f);
  }
  // Near plane at depth 0, far plane at depth 1.
  const glm::vec4 nearClip = c.projection() * glm::vec4(0.0f, 0.0f, -c.nearPlane, 1.0f);
  const glm::vec4 farClip = c.projection() * glm::vec4(0.0f, 0.0f, -c.farPlane, 1.0f);
  EXPECT_NEAR(nearClip.z / nearClip.w, 0.0f, 1e-5f);
  EXPECT_NEAR(farClip.z / farClip.w, 1.0f, 1e-5f);
}

TEST(Camera, ViewDepthIsDistanceAlongForward) {
  const Camera c = sampleCamera();
  EXPECT_NEAR(c.viewDepth(c.target), glm::length(c.target - c.eye), 1e-6f);
  EXPECT_NEAR(c.viewDepth(c.eye), 0.0f, 1e-7f);
}

TEST(Camera, OrbitCameraPlacesEye) {
  const glm::vec3 target{0.0f, 0.05f, 0.0f};
  const Camera front = orbitCamera(target, 0.7f, 0.0f, 0.0f, 800, 600);
  EXPECT_NEAR(front.eye.x, 0.0f, 1e-6f);
  EXPECT_NEAR(front.eye.y, 0.05f, 1e-6f);
  EXPECT_NEAR(front.eye.z, 0.7f, 1e-6f);
  EXPECT_EQ(front.width, 800);
  EXPECT_EQ(front.height, 600);

  const Camera side = orbitCamera(target, 0.7f, 90.0f, 0.0f, 800, 600);
  EXPECT_NEAR(side.eye.x, 0.7f, 1e-6f);
  EXPECT_NEAR(side.eye.z, 0.0f, 1e-6f);

  const Camera high = orbitCamera(target, 0.7f, 30.0f, 40.0f, 800, 600, 50.0f);
  EXPECT_NEAR(glm::length(high.eye - target), 0.7f, 1e-6f);
  EXPECT_NEAR(high.eye.y - target.y, 0.7f * std::sin(glm::radians(40.0f)), 1e-6f);
  EXPECT_EQ(high.fovYDegrees, 50.0f);

  // Straight down still has a usable up vector: the image is not degenerate.
  const Camera top = orbitCamera(target, 0.7f, 0.0f, 90.0f, 800, 600);
  const auto ray = top.rayThroughPixel({400.0f, 300.0f});
  EXPECT_NEAR(ray.direction.y, -1.0f, 1e-5f);
  const glm::vec2 back = top.project(target + glm::vec3(0.05f, 0.0f, 0.0f));
  EXPECT_TRUE(std::isfinite(back.x) && std::isfinite(back.y));
  EXPECT_GT(back.x, 400.0f);
}
