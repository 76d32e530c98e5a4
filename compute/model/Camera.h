// A perspective camera as the user saw the head: the same camera lifts stroke pixels into 3D
// during capture and renders pictures. Pixel (0,0) is the top-left corner; y grows downward; pixel
// centres are at +0.5. Projection follows Vulkan: clip y down, depth in [0,1].
#pragma once

#include <glm/glm.hpp>

namespace hs::compute {

struct Ray {
  glm::vec3 origin{0.0f};
  glm::vec3 direction{0.0f, 0.0f, -1.0f}; // unit
};

struct Camera {
  glm::vec3 eye{0.0f, 0.1f, 0.7f};
  glm::vec3 target{0.0f, 0.05f, 0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float fovYDegrees = 35.0f;
  int width = 1280;
  int height = 720;
  float nearPlane = 0.01f;
  float farPlane = 10.0f;

  glm::vec3 forward() const;
  glm::mat4 view() const;
  glm::mat4 projection() const;
  glm::mat4 viewProjection() const { return projection() * view(); }
  // The ray from the eye through a pixel position.
  Ray rayThroughPixel(glm::vec2 pixel) const;
  // Pixel position of a world point (x right, y down), and its view depth (distance along forward).
  glm::vec2 project(glm::vec3 world) const;
  float viewDepth(glm::vec3 world) const;
};

// A camera orbiting `target` at `distance`, azimuth around +y from +z, elevation above the xz plane.
Camera orbitCamera(glm::vec3 target, float distance, float azimuthDegrees, float elevationDegrees,
                   int width, int height, float fovYDegrees = 35.0f);

} // namespace hs::compute
