// Loop gestures (§3.4): a loop drawn inside a stroke marks a curl. Detection works on the 2D
// stroke as drawn on the screen; a detected loop's 3D points are then remapped onto a helix.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include <glm/glm.hpp>

namespace hs::compute {

// A loop closed where segment `firstSegment` (points first..first+1) crosses segment `lastSegment`
// (points last..last+1), lastSegment > firstSegment + 1. The loop's own points are
// firstSegment+1 .. lastSegment.
struct Loop {
  std::size_t firstSegment = 0;
  std::size_t lastSegment = 0;
  glm::vec2 crossing{0.0f}; // screen position of the intersection
};

struct LoopOptions {
  // A loop polygon counts as convex when its area is at least this fraction of its convex hull's
  // (hand-drawn loops are never exactly convex).
  float minConvexity = 0.85f;
  // Loops with fewer points than this are ignored (too small to be a deliberate gesture).
  std::size_t minPoints = 4;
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

} // namespace hs::compute
