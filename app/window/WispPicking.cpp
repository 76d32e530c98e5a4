#include "WispPicking.h"

#include <algorithm>
#include <limits>

namespace hs::app {

namespace {

// Distance from `p` to segment ab, and where along it (0 at a, 1 at b).
std::pair<float, float> toSegment(glm::vec2 p, glm::vec2 a, glm::vec2 b) {
  const glm::vec2 ab = b - a;
  const float length2 = glm::dot(ab, ab);
  const float t = length2 > 0.0f ? std::clamp(glm::dot(p - a, ab) / length2, 0.0f, 1.0f) : 0.0f;
  return {glm::distance(p, a + t * ab), t};
}

// Whether the head hides `point` from the camera.
bool hidden(const compute::Camera& camera, const compute::Head& head, glm::vec3 point) {
  const glm::vec3 toPoint = point - camera.eye;
  const float distance = glm::length(toPoint);
  if (distance <= 0.0f) return false;
  const auto hit = head.raycast(camera.eye, toPoint / distance);
  // Points on the scalp (roots) sit on the surface: only a hit clearly in front hides them.
  return hit && hit->t < distance - 1e-3f;
}

} // namespace

std::optional<std::size_t> pickWisp(std::span<const std::vector<glm::vec3>> skeletons, const compute::Camera& camera,
                                    const compute::Head& head, glm::vec2 pixel, float maxPixels) {
  std::optional<std::size_t> best;
  float bestDistance = std::numeric_limits<float>::infinity();
  for (std::size_t w = 0; w < skeletons.size(); ++w) {
    const std::vector<glm::vec3>& points = skeletons[w];
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
      // Behind the eye: not on screen.
      if (camera.viewDepth(points[i]) <= camera.nearPlane || camera.viewDepth(points[i + 1]) <= camera.nearPlane)
        continue;
      const auto [distance, t] = toSegment(pixel, camera.project(points[i]), camera.project(points[i + 1]));
      if (distance > maxPixels || distance >= bestDistance) continue;
      // Only what is seen can be clicked: the closest point of the segment must not be behind the head.
      if (hidden(camera, head, glm::mix(points[i], points[i + 1], t))) continue;
      bestDistance = distance;
      best = w;
    }
  }
  return best;
}

} // namespace hs::app
