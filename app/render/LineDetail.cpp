#include "LineDetail.h"

#include <algorithm>
#include <cmath>

namespace hs::app {

namespace {

float cross2(glm::vec2 a, glm::vec2 b) { return a.x * b.y - a.y * b.x; }

} // namespace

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

std::vector<std::uint32_t> lineStrip(const gpu::StrandGpu& strand, std::span<const glm::vec4> renderPoints,
                                     const glm::mat4& viewProjection, glm::vec2 viewport, float tolerance) {
  const std::uint32_t n = strand.renderPointCount;
  std::vector<glm::vec2> screen(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    const glm::vec4 clip = viewProjection * glm::vec4(glm::vec3(renderPoints[strand.firstRenderPoint + i]), 1.0f);
    screen[i] = clip.w > 1e-4f ? glm::vec2(clip) / clip.w * 0.5f * viewport : glm::vec2(std::nanf(""));
  }
  std::vector<std::uint32_t> out = keptLinePoints(screen, tolerance);
  for (std::uint32_t& k : out) k += strand.firstRenderPoint;
  out.resize(n + 1, kRestartIndex);
  return out;
}

} // namespace hs::app
