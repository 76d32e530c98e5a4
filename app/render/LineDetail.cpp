#include "LineDetail.h"

#include <cmath>

namespace hs::app {

namespace {

float distanceToSegment(glm::vec2 p, glm::vec2 a, glm::vec2 b) {
  const glm::vec2 d = b - a;
  const float t = glm::clamp(glm::dot(p - a, d) / std::max(glm::dot(d, d), 1e-12f), 0.0f, 1.0f);
  return glm::length(p - a - t * d);
}

} // namespace

std::uint32_t lineStride(std::span<const glm::vec2> screen, std::uint32_t first, std::uint32_t samples,
                         float tolerance) {
  if (samples > kLineDetailMaxSamples || !(tolerance > 0.0f)) return 1;
  for (std::uint32_t j = 0; j <= samples; ++j)
    if (std::isnan(screen[first + j].x)) return 1; // behind the eye: every point
  for (std::uint32_t stride = samples; stride > 1; stride /= 2) {
    if (samples % stride != 0) continue;
    bool close = true;
    for (std::uint32_t j = 1; j < samples && close; ++j) {
      if (j % stride == 0) continue;
      const std::uint32_t a = j / stride * stride;
      close = distanceToSegment(screen[first + j], screen[first + a], screen[first + a + stride]) <= tolerance;
    }
    if (close) return stride;
  }
  return 1;
}

std::vector<std::uint32_t> lineStrip(const gpu::StrandGpu& strand, std::span<const glm::vec4> renderPoints,
                                     const glm::mat4& viewProjection, glm::vec2 viewport, float tolerance) {
  const std::uint32_t n = strand.renderPointCount;
  std::vector<glm::vec2> screen(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    const glm::vec4 clip = viewProjection * glm::vec4(glm::vec3(renderPoints[strand.firstRenderPoint + i]), 1.0f);
    screen[i] = clip.w > 1e-4f ? glm::vec2(clip) / clip.w * 0.5f * viewport : glm::vec2(std::nanf(""));
  }
  std::vector<std::uint32_t> out;
  out.reserve(n + 1);
  if (n > 0) out.push_back(strand.firstRenderPoint);
  const bool even = strand.pointCount > 1 && n > 1 && (n - 1) % (strand.pointCount - 1) == 0;
  const std::uint32_t samples = even ? (n - 1) / (strand.pointCount - 1) : (n > 1 ? n - 1 : 1);
  for (std::uint32_t first = 0; first + 1 < n; first += samples) {
    const std::uint32_t stride = even ? lineStride(screen, first, samples, tolerance) : 1;
    for (std::uint32_t j = stride; j <= samples; j += stride) out.push_back(strand.firstRenderPoint + first + j);
  }
  out.resize(n + 1, 0xFFFFFFFFu);
  return out;
}

} // namespace hs::app
