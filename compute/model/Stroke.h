// A pen stroke as drawn and the skeleton capture makes of it (§3.1-§3.4): the data a scene file
// stores for a wisp. Capture itself (compute/capture/) turns the one into the other.
#pragma once

#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#include "Camera.h"

namespace hs::compute {

struct LoopOptions {
  // A loop polygon counts as convex when its area is at least this fraction of its convex hull's
  // (hand-drawn loops are never exactly convex).
  float minConvexity = 0.85f;
  // Loops with fewer points than this are ignored (too small to be a deliberate gesture).
  std::size_t minPoints = 4;
};

struct StrokeSample {
  glm::vec2 screen{0.0f}; // pixels in the stroke's camera
  float pressure = 0.5f;  // [0,1]
  float tiltX = 0.0f;     // degrees from vertical, toward +x of the tablet
  float tiltY = 0.0f;     // degrees from vertical, toward +y of the tablet
  double time = 0.0;      // seconds since the stroke began
};

struct Stroke {
  Camera camera;
  std::vector<StrokeSample> samples;
};

struct CapturedPoint {
  glm::vec3 position{0.0f};
  float closeness = 0.0f;
  float fuzziness = 0.0f;
};

struct CapturedWisp {
  glm::vec2 rootUV{0.0f};
  std::vector<CapturedPoint> points; // points[0] is the root, on the patch
  std::size_t loopCount = 0;         // loops turned into helices
};

struct CaptureOptions {
  float pointSpacingPixels = 12.0f; // the stroke is resampled to about this spacing on screen
  float surfaceMargin = 0.004f;     // no point closer to the head than this (scene units)
  std::size_t maxControlPoints = 48;
  LoopOptions loops;
  float helixPitchFactor = 1.2f; // helix pitch per loop, in loop radii (loopToHelix)
};

} // namespace hs::compute
