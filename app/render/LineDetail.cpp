#include "LineDetail.h"

#include <algorithm>
#include <cmath>

namespace hs::app {

namespace {

float cross2(glm::vec2 a, glm::vec2 b) { return a.x * b.y - a.y * b.x; }

// The shrunk ellipsoid's smallest semi-axis, as a fraction of the found one's, below which the
// occluder hides too little to be worth its test.
constexpr float kSmallestOccluder = 0.25f;

} // namespace

LineOccluder lineOccluder(const std::optional<compute::Ellipsoid>& ellipsoid, const compute::Bounds& bounds,
                          glm::vec3 eye, float focalPixels, float linePixels) {
  if (!ellipsoid || !(focalPixels > 0.0f) || !(linePixels > 0.0f)) return {};
  if (glm::all(glm::greaterThanEqual(eye, bounds.min)) && glm::all(glm::lessThanEqual(eye, bounds.max))) return {};
  const glm::vec3 radii = ellipsoid->radii;
  const float smallest = std::min({radii.x, radii.y, radii.z}), largest = std::max({radii.x, radii.y, radii.z});
  // The pixels around a hidden segment a line fills, at the farthest the ellipsoid reaches, in
  // scene units, twice over: shrunk by that about its centre, it leaves that much of the ellipsoid
  // around every ray it stops (a scaled ellipsoid's surface is at least the smallest semi-axis
  // times the scale's change inside the original's).
  const float pixels = 0.5f * linePixels + 1.5f;
  const float farthest = glm::distance(eye, ellipsoid->center) + largest;
  const float inset = 2.0f * pixels * farthest / focalPixels;
  const float shrink = 1.0f - inset / smallest;
  if (!(shrink > kSmallestOccluder)) return {};
  LineOccluder occluder;
  occluder.scale = 1.0f / (shrink * radii);
  occluder.offset = -ellipsoid->center * occluder.scale;
  occluder.eye = eye * occluder.scale + occluder.offset;
  occluder.active = glm::dot(occluder.eye, occluder.eye) > 1.0f;
  return occluder;
}

bool hiddenBy(const LineOccluder& occluder, glm::vec3 p) {
  // |eye + t (q - eye)|^2 = 1 for t in (0, 1): the eye is outside the unit ball, so both roots
  // are ahead when b < 0, and the ball is left before p when the far root is below 1.
  const glm::vec3 q = p * occluder.scale + occluder.offset;
  const glm::vec3 d = q - occluder.eye;
  const float a = glm::dot(d, d), b = glm::dot(occluder.eye, d), c = glm::dot(occluder.eye, occluder.eye) - 1.0f;
  const float disc = b * b - a * c;
  return occluder.active && b < 0.0f && disc > 0.0f && std::sqrt(disc) - b < a;
}

std::vector<std::uint32_t> keptLinePoints(std::span<const glm::vec2> screen, float tolerance) {
  const auto n = static_cast<std::uint32_t>(screen.size());
  std::vector<std::uint32_t> kept;
  if (n == 0) return kept;
  kept.push_back(0);
  const auto isAhead = [&](std::uint32_t k) { return !std::isnan(screen[k].x); };
  glm::vec2 anchor = screen[0];
  bool anchorAhead = isAhead(0);
  std::uint32_t anchorIndex = 0;
  bool narrowed = false; // no point beyond the tolerance since the anchor: every direction
  glm::vec2 left(0.0f), right(0.0f);
  float reach = 0.0f; // the farthest a point since the anchor has come from it
  for (std::uint32_t k = 1; k < n; ++k) {
    const glm::vec2 p = screen[k];
    const bool ahead = isAhead(k);
    bool every = !(tolerance > 0.0f) || !ahead || !anchorAhead;
    glm::vec2 v = p - anchor;
    float d = glm::length(v);
    glm::vec2 dir = v / std::max(d, 1e-12f);
    const bool outside = narrowed && (cross2(right, dir) < 0.0f || cross2(dir, left) < 0.0f);
    if ((every || outside || d < reach - tolerance) && anchorIndex + 1 != k) {
      // The chord ends at the point before, the next anchor, from which p is seen again.
      anchorIndex = k - 1;
      kept.push_back(anchorIndex);
      anchor = screen[anchorIndex];
      anchorAhead = isAhead(anchorIndex);
      v = p - anchor;
      d = glm::length(v);
      dir = v / std::max(d, 1e-12f);
      narrowed = false;
      reach = 0.0f;
      every = !(tolerance > 0.0f) || !ahead || !anchorAhead;
    }
    if (every) {
      anchorIndex = k;
      kept.push_back(k);
      anchor = p;
      anchorAhead = ahead;
      narrowed = false;
      reach = 0.0f;
    } else if (d > tolerance) {
      // The directions within the tolerance of p: its own, turned either way by asin(tolerance / d).
      const float sine = tolerance / d, cosine = std::sqrt(1.0f - sine * sine);
      const glm::vec2 l(dir.x * cosine - dir.y * sine, dir.x * sine + dir.y * cosine);
      const glm::vec2 r(dir.x * cosine + dir.y * sine, dir.y * cosine - dir.x * sine);
      left = narrowed && cross2(left, l) > 0.0f ? left : l;
      right = narrowed && cross2(r, right) > 0.0f ? right : r;
      narrowed = true;
      reach = std::max(reach, d);
    }
  }
  if (n > 1 && anchorIndex != n - 1) kept.push_back(n - 1);
  return kept;
}

std::vector<std::uint32_t> drawnLinePoints(std::span<const std::uint32_t> kept, const std::vector<bool>& hidden) {
  std::size_t first = kept.size(), last = 0; // the first and last segments drawn, by their end
  for (std::size_t k = 1; k < kept.size(); ++k)
    if (!hidden[kept[k - 1]] || !hidden[kept[k]]) {
      first = std::min(first, k);
      last = k;
    }
  if (first == kept.size()) return {};
  return {kept.begin() + static_cast<std::ptrdiff_t>(first - 1), kept.begin() + static_cast<std::ptrdiff_t>(last + 1)};
}

std::vector<std::uint32_t> lineStrip(const gpu::StrandGpu& strand, std::span<const glm::vec4> renderPoints,
                                     const glm::mat4& viewProjection, glm::vec2 viewport, float tolerance,
                                     const LineOccluder& occluder) {
  const std::uint32_t n = strand.renderPointCount;
  std::vector<glm::vec2> screen(n);
  std::vector<bool> hidden(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    const glm::vec3 p(renderPoints[strand.firstRenderPoint + i]);
    const glm::vec4 clip = viewProjection * glm::vec4(p, 1.0f);
    screen[i] = clip.w > 1e-4f ? glm::vec2(clip) / clip.w * 0.5f * viewport : glm::vec2(std::nanf(""));
    hidden[i] = hiddenBy(occluder, p);
  }
  std::vector<std::uint32_t> out = drawnLinePoints(keptLinePoints(screen, tolerance), hidden);
  for (std::uint32_t& k : out) k += strand.firstRenderPoint;
  out.resize(n + 1, kRestartIndex);
  return out;
}

} // namespace hs::app
