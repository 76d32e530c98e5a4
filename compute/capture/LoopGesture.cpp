// Loop gestures (§3.4): finding curls drawn as loops in a 2D stroke, and turning each into one turn
// of a helix in 3D. Detection is purely 2D (what the artist saw); the helix is built from the 3D
// points the stroke was lifted to.
#include "LoopGesture.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>

namespace hs::compute {

namespace {

float cross2(glm::vec2 a, glm::vec2 b) { return a.x * b.y - a.y * b.x; }

struct Crossing {
  glm::vec2 point;
  float t; // along the first segment
  float u; // along the second
};

// Proper crossings only: both parameters strictly inside (0,1). Touching end points and collinear
// overlaps are not loops a pen draws on purpose, and adjacent segments always share an end point.
std::optional<Crossing> properCrossing(glm::vec2 p0, glm::vec2 p1, glm::vec2 q0, glm::vec2 q1) {
  const glm::vec2 d = p1 - p0;
  const glm::vec2 e = q1 - q0;
  const float denom = cross2(d, e);
  const float scale = glm::length(d) * glm::length(e);
  if (!(std::abs(denom) > 1e-7f * scale)) return std::nullopt; // parallel or degenerate
  const glm::vec2 w = q0 - p0;
  const float t = cross2(w, e) / denom;
  const float u = cross2(w, d) / denom;
  if (!(t > 0.0f && t < 1.0f && u > 0.0f && u < 1.0f)) return std::nullopt;
  return Crossing{p0 + t * d, t, u};
}

float polygonArea(std::span<const glm::vec2> poly) {
  float twice = 0.0f;
  for (std::size_t k = 0; k < poly.size(); ++k) {
    twice += cross2(poly[k], poly[(k + 1) % poly.size()]);
  }
  return 0.5f * std::abs(twice);
}

// Andrew's monotone chain; returns the hull counter-clockwise without repeating the first point.
std::vector<glm::vec2> convexHull(std::vector<glm::vec2> pts) {
  std::sort(pts.begin(), pts.end(),
            [](glm::vec2 a, glm::vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  if (pts.size() < 3) return pts;
  std::vector<glm::vec2> hull(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross2(hull[k - 1] - hull[k - 2], pts[i] - hull[k - 2]) <= 0.0f) --k;
    hull[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross2(hull[k - 1] - hull[k - 2], pts[i] - hull[k - 2]) <= 0.0f) --k;
    hull[k++] = pts[i];
  }
  hull.resize(k - 1);
  return hull;
}

// §3.4 asks for a convex polygon, but a hand-drawn loop always has small dents and wobbles, so an
// exact test would reject nearly every real curl. Comparing the polygon's area with its convex
// hull's accepts slightly dented loops and still rejects figure-eights (whose signed areas cancel)
// and loops with a deep notch.
bool convexEnough(std::span<const glm::vec2> poly, float minConvexity) {
  const float area = polygonArea(poly);
  const float hullArea = polygonArea(convexHull({poly.begin(), poly.end()}));
  if (!(hullArea > 0.0f)) return false;
  return area >= minConvexity * hullArea;
}

void checkLoop(std::size_t pointCount, const Loop& loop) {
  if (loop.lastSegment < loop.firstSegment + 2 || loop.lastSegment + 1 >= pointCount) {
    throw std::invalid_argument("loop segments " + std::to_string(loop.firstSegment) + ".." +
                                std::to_string(loop.lastSegment) + " do not fit a stroke of " +
                                std::to_string(pointCount) + " points");
  }
}

glm::vec3 anyPerpendicular(glm::vec3 v) {
  const glm::vec3 other = std::abs(v.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  return glm::normalize(glm::cross(v, other));
}

// Component of d in the drawing plane (perpendicular to the unit view), normalised; nullopt if
// d is (nearly) along the view.
std::optional<glm::vec3> inPlaneDirection(glm::vec3 d, glm::vec3 view) {
  const glm::vec3 p = d - view * glm::dot(d, view);
  const float len = glm::length(p);
  if (!(len > 0.0f) || !(len > 1e-6f * glm::length(d))) return std::nullopt;
  return p / len;
}

float wrapAngle(float a) {
  constexpr float kPi = std::numbers::pi_v<float>;
  while (a > kPi) a -= 2.0f * kPi;
  while (a < -kPi) a += 2.0f * kPi;
  return a;
}

} // namespace

std::vector<Loop> findLoops(std::span<const glm::vec2> points, const LoopOptions& options) {
  std::vector<Loop> loops;
  if (points.size() < 4) return loops;
  const std::size_t segmentCount = points.size() - 1;
  std::vector<glm::vec2> polygon;
  std::size_t i = 0;
  while (i + 2 < segmentCount) {
    // Constraint 1: of all later segments crossing segment i, only the nearest one counts.
    std::optional<Crossing> nearest;
    std::size_t j = i + 2;
    for (; j < segmentCount; ++j) {
      nearest = properCrossing(points[i], points[i + 1], points[j], points[j + 1]);
      if (nearest) break;
    }
    if (nearest) {
      polygon.assign(1, nearest->point);
      polygon.insert(polygon.end(), points.begin() + static_cast<std::ptrdiff_t>(i + 1),
                     points.begin() + static_cast<std::ptrdiff_t>(j + 1));
      // Constraint 2: the enclosed polygon must be (nearly) convex.
      if (polygon.size() >= options.minPoints && convexEnough(polygon, options.minConvexity)) {
        loops.push_back(Loop{i, j, nearest->point, nearest->t, nearest->u});
        i = j + 1; // loops do not overlap
        continue;
      }
    }
    ++i;
  }
  return loops;
}

glm::vec3 Helix::at(float s) const {
  const float angle = 2.0f * std::numbers::pi_v<float> * s;
  return axisPoint + axis * (pitch * s) +
         radius * (std::cos(angle) * radial + std::sin(angle) * binormal);
}

namespace {

struct LoopFrame {
  Helix helix;
  glm::vec3 focal{0.0f};
  glm::vec3 inPlaneNormal{0.0f}; // e1: in the drawing plane, perpendicular to the axis
  float sweep = 0.0f;            // signed angle the drawn loop turns about the focal point
};

LoopFrame loopFrame(std::span<const glm::vec3> points, const Loop& loop, glm::vec3 viewDir,
                    float pitchFactor) {
  checkLoop(points.size(), loop);
  const std::size_t i = loop.firstSegment;
  const std::size_t j = loop.lastSegment;
  const glm::vec3 view = glm::normalize(viewDir);

  LoopFrame f;
  Helix& h = f.helix;
  h.start = glm::mix(points[i], points[i + 1], std::clamp(loop.firstParam, 0.0f, 1.0f));
  std::optional<glm::vec3> axis = inPlaneDirection(points[j + 1] - points[i], view);
  if (!axis) axis = inPlaneDirection(points.back() - points.front(), view);
  h.axis = axis.value_or(anyPerpendicular(view));
  f.inPlaneNormal = glm::normalize(glm::cross(view, h.axis));

  glm::vec3 sum{0.0f};
  for (std::size_t k = i + 1; k <= j; ++k) sum += points[k];
  f.focal = sum / static_cast<float>(j - i);

  float radiusSum = 0.0f;
  for (std::size_t k = i + 1; k <= j; ++k) {
    const glm::vec3 q = points[k] - f.focal;
    radiusSum += glm::length(q - h.axis * glm::dot(q, h.axis));
  }
  h.radius = radiusSum / static_cast<float>(j - i);
  h.pitch = pitchFactor * h.radius;

  // The helix begins at the crossing, on the same side of the axis as the drawn crossing is of
  // the focal point, so the curl stays where it was drawn.
  const float side = glm::dot(h.start - f.focal, f.inPlaneNormal);
  h.radial = side < 0.0f ? -f.inPlaneNormal : f.inPlaneNormal;
  h.axisPoint = h.start - h.radius * h.radial;

  // Angle about the focal point in the drawing plane, unwrapped along the loop as drawn and back to
  // the crossing: its total is the loop's turn (about +-2 pi) and its sign the drawing direction.
  auto angleOf = [&](glm::vec3 p) {
    const glm::vec3 q = p - f.focal;
    return std::atan2(glm::dot(q, h.axis), glm::dot(q, f.inPlaneNormal));
  };
  float previous = angleOf(h.start);
  for (std::size_t k = i + 1; k <= j + 1; ++k) {
    const float a = angleOf(k <= j ? points[k] : h.start);
    f.sweep += wrapAngle(a - previous);
    previous = a;
  }
  // Drawn counter-clockwise in (e1, axis) the helix turns first toward the viewer, else away.
  h.binormal = f.sweep >= 0.0f ? -view : view;
  return f;
}

} // namespace

Helix loopHelix(std::span<const glm::vec3> points, const Loop& loop, glm::vec3 viewDir,
                float pitchFactor) {
  return loopFrame(points, loop, viewDir, pitchFactor).helix;
}

void loopToHelix(std::vector<glm::vec3>& points, const Loop& loop, glm::vec3 viewDir,
                 float pitchFactor) {
  const LoopFrame f = loopFrame(points, loop, viewDir, pitchFactor);
  const Helix& h = f.helix;
  const std::size_t i = loop.firstSegment;
  const std::size_t j = loop.lastSegment;

  // Turn fraction of each loop point from its unwrapped angle. A loop that does not wind about its
  // centroid (|sweep| well under a turn) falls back to the arc-length fraction. Hand-drawn loops
  // wobble, so the fraction is kept non-decreasing: the curl never runs backwards along its axis.
  std::vector<float> fraction(j - i, 0.0f);
  if (std::abs(f.sweep) > std::numbers::pi_v<float>) {
    auto angleOf = [&](glm::vec3 p) {
      const glm::vec3 q = p - f.focal;
      return std::atan2(glm::dot(q, h.axis), glm::dot(q, f.inPlaneNormal));
    };
    float previous = angleOf(h.start);
    float turned = 0.0f;
    for (std::size_t k = i + 1; k <= j; ++k) {
      const float a = angleOf(points[k]);
      turned += wrapAngle(a - previous);
      previous = a;
      fraction[k - i - 1] = turned / f.sweep;
    }
  } else {
    std::vector<float> arc(j - i + 1, 0.0f);
    glm::vec3 last = h.start;
    float total = 0.0f;
    for (std::size_t k = i + 1; k <= j + 1; ++k) {
      const glm::vec3 p = k <= j ? points[k] : h.start;
      total += glm::length(p - last);
      last = p;
      arc[k - i - 1] = total;
    }
    for (std::size_t k = 0; k < fraction.size(); ++k) {
      fraction[k] = total > 0.0f ? arc[k] / total : static_cast<float>(k + 1) / static_cast<float>(arc.size());
    }
  }
  float floor = 0.0f;
  for (std::size_t k = i + 1; k <= j; ++k) {
    floor = std::clamp(fraction[k - i - 1], floor, 1.0f);
    points[k] = h.at(floor);
  }
  const glm::vec3 shift = h.axis * h.pitch;
  for (std::size_t k = j + 1; k < points.size(); ++k) points[k] += shift;
}

} // namespace hs::compute
