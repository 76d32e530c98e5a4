// Loop gestures (§3.4): a loop drawn inside a stroke marks a curl. Detection works on the 2D
// stroke as drawn on the screen; a detected loop's 3D points are then remapped onto a helix.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "Stroke.h"

namespace hs::compute {

// A loop closed where segment `firstSegment` (points first..first+1) crosses segment `lastSegment`
// (points last..last+1), lastSegment > firstSegment + 1. The loop's own points are
// firstSegment+1 .. lastSegment.
struct Loop {
  std::size_t firstSegment = 0;
  std::size_t lastSegment = 0;
  glm::vec2 crossing{0.0f}; // screen position of the intersection
  // Where the crossing lies along each segment, in [0,1] (findLoops sets both). loopToHelix finds
  // the 3D crossing on segment firstSegment at firstParam: a stroke lifted onto a plane facing the
  // camera keeps its 2D segment parameters.
  float firstParam = 0.5f;
  float lastParam = 0.5f;
};


// Finds loops in a 2D polyline. For each segment only the nearest crossing segment (fewest
// segments apart) is kept; a crossing whose enclosed polygon is not convex is discarded; loops do
// not overlap (scanning from the root, a found loop's points are skipped).
std::vector<Loop> findLoops(std::span<const glm::vec2> points, const LoopOptions& options = {});

// Maps the points of a loop onto a helix, in place. `points` are the stroke's 3D points; `viewDir`
// is the direction the stroke was drawn along (camera forward). The helix axis lies in the drawing
// plane along the stroke's direction through the crossing; its radius is the loop's mean radius
// about its focal point (the centroid); one turn per loop with pitch `pitchFactor` times the
// radius. Points after the loop are shifted along the axis by the pitch, so the strand continues.
void loopToHelix(std::vector<glm::vec3>& points, const Loop& loop, glm::vec3 viewDir,
                 float pitchFactor = 1.2f);

// The helix loopToHelix maps a loop onto, for inspection and tests. Point at turn fraction s in
// [0,1]: axisPoint + axis * (pitch * s) + radius * (cos(2 pi s) * radial + sin(2 pi s) * binormal),
// which is `start` at s = 0 and start + axis * pitch at s = 1.
struct Helix {
  glm::vec3 start{0.0f};     // the 3D crossing point
  glm::vec3 axis{0.0f};      // unit, in the drawing plane, along the stroke through the crossing
  glm::vec3 axisPoint{0.0f}; // on the axis, level with start
  glm::vec3 radial{0.0f};    // unit, from axisPoint toward start (in the drawing plane)
  glm::vec3 binormal{0.0f};  // unit, along the view (toward or away from the viewer)
  float radius = 0.0f;
  float pitch = 0.0f;

  glm::vec3 at(float s) const;
};

// Throws std::invalid_argument when the loop's segments are not inside `points`.
Helix loopHelix(std::span<const glm::vec3> points, const Loop& loop, glm::vec3 viewDir,
                float pitchFactor = 1.2f);

} // namespace hs::compute
