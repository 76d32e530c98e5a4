#include "OrbitView.h"

#include <algorithm>
#include <cmath>

namespace hs::app {

OrbitView OrbitView::lookingAs(const compute::Camera& camera) {
  OrbitView v;
  v.target = camera.target;
  v.fovYDegrees = camera.fovYDegrees;
  const glm::vec3 offset = camera.eye - camera.target;
  const float length = glm::length(offset);
  if (!(length > 0.0f) || !std::isfinite(length)) return v; // an eye on its target: the default view
  v.distance = std::clamp(length, kNearest, kFarthest);
  const glm::vec3 d = offset / length;
  v.elevation = std::clamp(glm::degrees(std::asin(std::clamp(d.y, -1.0f, 1.0f))), -kSteepest, kSteepest);
  v.azimuth = glm::degrees(std::atan2(d.x, d.z));
  return v;
}

void OrbitView::drag(glm::vec2 pixels) {
  azimuth -= kDegreesPerPixel * pixels.x;
  elevation = std::clamp(elevation + kDegreesPerPixel * pixels.y, -kSteepest, kSteepest);
}

void OrbitView::zoom(float steps) { distance = std::clamp(distance * std::pow(kZoomPerStep, steps), kNearest, kFarthest); }

compute::Camera OrbitView::camera(int width, int height) const {
  return compute::orbitCamera(target, distance, azimuth, elevation, width, height, fovYDegrees);
}

} // namespace hs::app
