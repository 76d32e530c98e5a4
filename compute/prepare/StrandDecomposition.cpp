#include "StrandDecomposition.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "Head.h"

namespace hs::compute {

namespace {

using glm::vec3;
using glm::vec4;

// True if the straight piece from a to b comes closer to the head than the margin.
bool pieceTouchesHead(vec3 a, vec3 b, const Head& head, float margin) {
  constexpr int kSamples = 16;
  for (int i = 1; i < kSamples; ++i) {
    const float t = static_cast<float>(i) / kSamples;
    if (head.signedDistance(a + t * (b - a)) < margin) return true;
  }
  return false;
}

void splitAxis(std::span<const CapturedPoint> p, std::size_t first, std::size_t last, const Head* head, float margin,
               std::vector<std::size_t>& breaks) {
  if (head && last > first + 1 && pieceTouchesHead(p[first].position, p[last].position, *head, margin)) {
    const vec3 a = p[first].position;
    const vec3 axis = p[last].position - a;
    const float len2 = std::max(glm::dot(axis, axis), 1e-20f);
    std::size_t farthest = first + 1;
    float best = -1.0f;
    for (std::size_t j = first + 1; j < last; ++j) {
      const vec3 d = p[j].position - a;
      const float off = glm::length(d - (glm::dot(d, axis) / len2) * axis);
      if (off > best) best = off, farthest = j;
    }
    splitAxis(p, first, farthest, head, margin, breaks);
    splitAxis(p, farthest, last, head, margin, breaks);
    return;
  }
  breaks.push_back(last);
}

vec3 fromFrame(const gpu::FrameGpu& f, vec3 local) {
  return local.x * vec3(f.tangent) + local.y * vec3(f.normal) + local.z * vec3(f.binormal);
}

vec3 toFrame(const gpu::FrameGpu& f, vec3 world) {
  return {glm::dot(world, vec3(f.tangent)), glm::dot(world, vec3(f.normal)), glm::dot(world, vec3(f.binormal))};
}

} // namespace

std::vector<gpu::FrameGpu> chainFrames(std::span<const vec3> masses, const gpu::FrameGpu& rootFrame) {
  std::vector<gpu::FrameGpu> frames(masses.size());
  if (masses.empty()) return frames;
  frames[0] = rootFrame;
  vec3 normal(rootFrame.normal);
  for (std::size_t j = 1; j < masses.size(); ++j) {
    const vec3 d = masses[j] - masses[j - 1];
    const float len = glm::length(d);
    const vec3 t = len > 1e-12f ? d / len : vec3(frames[j - 1].tangent);
    vec3 n = normal - glm::dot(normal, t) * t;
    const float nLen = glm::length(n);
    // A segment turning by 90 degrees or more loses the normal; rebuild it from the binormal.
    n = nLen > 1e-6f ? n / nLen : glm::normalize(glm::cross(vec3(frames[j - 1].binormal), t));
    frames[j] = {vec4(t, 0.0f), vec4(n, 0.0f), vec4(glm::cross(t, n), 0.0f)};
    normal = n;
  }
  return frames;
}

Decomposition decomposeStrand(std::span<const CapturedPoint> points, vec3 rootNormal, const Head* head,
                              const DecompositionOptions& options) {
  const std::size_t n = points.size();
  if (n < 2) throw std::invalid_argument("a strand needs at least 2 control points to decompose");
  for (std::size_t j = 0; j < n; ++j) {
    const vec3 p = points[j].position;
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw std::invalid_argument("control point " + std::to_string(j) + " is not finite");
  }

  Decomposition out;
  std::vector<std::size_t> breaks{0};
  splitAxis(points, 0, n - 1, head, options.headMargin, breaks);
  out.axisPieces = breaks.size() - 1;

  // Masses: projections onto each axis piece, kept in order with a minimum spacing.
  out.masses.resize(n);
  for (std::size_t piece = 0; piece + 1 < breaks.size(); ++piece) {
    const std::size_t a = breaks[piece], b = breaks[piece + 1];
    const vec3 start = points[a].position;
    const vec3 chord = points[b].position - start;
    const float length = glm::length(chord);
    const vec3 axis = length > 1e-12f ? chord / length : vec3(0.0f, -1.0f, 0.0f);
    const float spacing = options.minSpacingFraction * length / static_cast<float>(b - a);
    std::vector<float> t(b - a + 1);
    t[0] = 0.0f;
    for (std::size_t j = a + 1; j < b; ++j)
      t[j - a] = std::max(glm::dot(points[j].position - start, axis), t[j - a - 1] + spacing);
    t[b - a] = length;
    // Masses pushed past the piece's end by the spacing rule are squeezed back evenly.
    if (b > a + 1 && t[b - a - 1] > length - spacing) {
      const float scale = (length - spacing) / t[b - a - 1];
      for (std::size_t j = a + 1; j < b; ++j) t[j - a] *= scale;
    }
    for (std::size_t j = a; j <= b; ++j) out.masses[j] = start + t[j - a] * axis;
  }
  out.masses[0] = points[0].position;

  // The root frame: tangent along the first physical segment, normal from the scalp.
  const vec3 t0 = glm::normalize(out.masses[1] - out.masses[0]);
  vec3 n0 = rootNormal - glm::dot(rootNormal, t0) * t0;
  if (glm::dot(n0, n0) < 1e-8f) n0 = glm::cross(t0, std::abs(t0.x) < 0.9f ? vec3(1, 0, 0) : vec3(0, 1, 0));
  n0 = glm::normalize(n0);
  out.rootFrame = {vec4(t0, 0.0f), vec4(n0, 0.0f), vec4(glm::cross(t0, n0), 0.0f)};

  out.rest = restData(points, out.masses, out.rootFrame);
  return out;
}

std::vector<gpu::MassRestGpu> restData(std::span<const CapturedPoint> points, std::span<const vec3> masses,
                                       const gpu::FrameGpu& rootFrame) {
  const std::vector<gpu::FrameGpu> frames = chainFrames(masses, rootFrame);
  std::vector<gpu::MassRestGpu> rest(masses.size());
  for (std::size_t j = 0; j < masses.size(); ++j) {
    gpu::MassRestGpu& r = rest[j];
    const float restLength = j == 0 ? 0.0f : glm::length(masses[j] - masses[j - 1]);
    r.target = vec4(masses[j], restLength);
    r.restDirection = j == 0 ? vec4(1, 0, 0, 0) : vec4(toFrame(rootFrame, vec3(frames[j].tangent)), 0.0f);
    r.detail = vec4(toFrame(frames[j], points[j].position - masses[j]), 0.0f);
  }
  return rest;
}

std::vector<vec3> reconstructControlPoints(std::span<const vec3> masses, std::span<const gpu::MassRestGpu> rest,
                                           const gpu::FrameGpu& rootFrame) {
  const std::vector<gpu::FrameGpu> frames = chainFrames(masses, rootFrame);
  std::vector<vec3> out(masses.size());
  for (std::size_t j = 0; j < masses.size(); ++j) out[j] = masses[j] + fromFrame(frames[j], vec3(rest[j].detail));
  return out;
}

} // namespace hs::compute
