// Camera maths shared by capture (pixel -> ray) and rendering (view/projection). Rays and
// project() are computed from the camera basis directly rather than by inverting the matrices, so
// a pixel survives the round trip ray -> point -> pixel to float rounding.
#include "Camera.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace hs::compute {

namespace {

struct Basis {
  glm::vec3 forward;
  glm::vec3 right;
  glm::vec3 up;
  float tanHalfY;
  float aspect;
};

Basis basisOf(const Camera& c) {
  Basis b{};
  b.forward = c.forward();
  glm::vec3 right = glm::cross(b.forward, c.up);
  // An up vector parallel to the view would leave the basis undefined; any perpendicular works.
  if (glm::dot(right, right) < 1e-12f) {
    right = glm::cross(b.forward, std::abs(b.forward.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0));
  }
  b.right = glm::normalize(right);
  b.up = glm::cross(b.right, b.forward);
  b.tanHalfY = std::tan(glm::radians(c.fovYDegrees) * 0.5f);
  b.aspect = static_cast<float>(c.width) / static_cast<float>(c.height);
  return b;
}

} // namespace

glm::vec3 Camera::forward() const { return glm::normalize(target - eye); }

glm::mat4 Camera::view() const { return glm::lookAt(eye, target, up); }

glm::mat4 Camera::projection() const {
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  glm::mat4 proj = glm::perspectiveRH_ZO(glm::radians(fovYDegrees), aspect, nearPlane, farPlane);
  // Vulkan's clip-space y points down; flipping here keeps pixel (0,0) at the top-left.
  proj[1][1] *= -1.0f;
  return proj;
}

Ray Camera::rayThroughPixel(glm::vec2 pixel) const {
  const Basis b = basisOf(*this);
  const float ndcX = 2.0f * pixel.x / static_cast<float>(width) - 1.0f;
  const float ndcY = 2.0f * pixel.y / static_cast<float>(height) - 1.0f; // +1 at the bottom
  const glm::vec3 dir =
      b.forward + b.right * (ndcX * b.tanHalfY * b.aspect) - b.up * (ndcY * b.tanHalfY);
  return Ray{eye, glm::normalize(dir)};
}

glm::vec2 Camera::project(glm::vec3 world) const {
  // Meaningful only for points in front of the eye (viewDepth > 0).
  const Basis b = basisOf(*this);
  const glm::vec3 d = world - eye;
  const float depth = glm::dot(d, b.forward);
  const float ndcX = glm::dot(d, b.right) / (depth * b.tanHalfY * b.aspect);
  const float ndcY = -glm::dot(d, b.up) / (depth * b.tanHalfY);
  return {(ndcX + 1.0f) * 0.5f * static_cast<float>(width),
          (ndcY + 1.0f) * 0.5f * static_cast<float>(height)};
}

float Camera::viewDepth(glm::vec3 world) const { return glm::dot(world - eye, forward()); }

Camera orbitCamera(glm::vec3 target, float distance, float azimuthDegrees, float elevationDegrees,
                   int width, int height, float fovYDegrees) {
  const float az = glm::radians(azimuthDegrees);
  const float el = glm::radians(elevationDegrees);
  const glm::vec3 offset{std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az)};
  Camera c;
  c.target = target;
  c.eye = target + distance * offset;
  // The derivative of the offset with respect to elevation: always perpendicular to the view and
  // equal to +y at zero elevation, so looking straight down or up still has a defined up.
  c.up = glm::vec3{-std::sin(el) * std::sin(az), std::cos(el), -std::sin(el) * std::cos(az)};
  c.width = width;
  c.height = height;
  c.fovYDegrees = fovYDegrees;
  return c;
}

} // namespace hs::compute
