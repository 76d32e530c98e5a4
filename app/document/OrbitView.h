// The sketching window's view of the head: a camera orbiting a target, turned by dragging and moved
// in and out with the wheel. Pure host code.
#pragma once

#include <glm/glm.hpp>

#include "Camera.h"

namespace hs::app {

struct OrbitView {
  glm::vec3 target{0.0f};
  float distance = 0.75f;  // scene units from the target, within [kNearest, kFarthest]
  float azimuth = 30.0f;   // degrees around +y from +z
  float elevation = 10.0f; // degrees above the xz plane, within +-kSteepest
  float fovYDegrees = 35.0f;

  static constexpr float kNearest = 0.2f;
  static constexpr float kFarthest = 5.0f;
  static constexpr float kSteepest = 80.0f;
  static constexpr float kDegreesPerPixel = 0.3f;
  static constexpr float kZoomPerStep = 0.9f; // distance factor of one wheel step toward the head

  // The view that sees what `camera` sees (its eye, target and field of view), clamped to the
  // view's limits.
  static OrbitView lookingAs(const compute::Camera& camera);
  // Turns by a pointer moved `pixels` (right: around to the left; down: from higher up).
  void drag(glm::vec2 pixels);
  // `steps` wheel steps closer (negative: farther).
  void zoom(float steps);
  compute::Camera camera(int width, int height) const;
};

} // namespace hs::app
