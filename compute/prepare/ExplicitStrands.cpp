#include "ExplicitStrands.h"

#include <algorithm>
#include <cmath>

namespace hs::compute {

namespace {

glm::vec3 tangentAt(std::span<const glm::vec3> points, std::size_t j) {
  const std::size_t prev = j == 0 ? 0 : j - 1;
  const std::size_t next = std::min(j + 1, points.size() - 1);
  const glm::vec3 d = points[next] - points[prev];
  const float len = glm::length(d);
  return len > 1e-12f ? d / len : glm::vec3(0.0f, -1.0f, 0.0f);
}

gpu::FrameGpu makeFrame(glm::vec3 tangent, glm::vec3 normal) {
  return {glm::vec4(tangent, 0.0f), glm::vec4(normal, 0.0f), glm::vec4(glm::cross(tangent, normal), 0.0f)};
}

// Cumulative length at each point, divided by the total (all zero for a strand of no length).
std::vector<float> lengthFractions(std::span<const glm::vec3> points) {
  std::vector<double> along(points.size(), 0.0);
  for (std::size_t j = 1; j < points.size(); ++j)
    along[j] = along[j - 1] + static_cast<double>(glm::length(points[j] - points[j - 1]));
  const double total = along.back();
  std::vector<float> fractions(points.size(), 0.0f);
  for (std::size_t j = 0; j < points.size(); ++j)
    fractions[j] = total > 0.0 ? static_cast<float>(along[j] / total) : 0.0f;
  return fractions;
}

} // namespace

std::vector<gpu::FrameGpu> skeletonRestFrames(std::span<const glm::vec3> skeleton, glm::vec3 rootNormal) {
  std::vector<gpu::FrameGpu> frames(skeleton.size());
  if (skeleton.empty()) return frames;
  glm::vec3 tangent = tangentAt(skeleton, 0);
  glm::vec3 normal = rootNormal - glm::dot(rootNormal, tangent) * tangent;
  if (glm::dot(normal, normal) < 1e-8f) {
    const glm::vec3 axis = std::abs(tangent.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    normal = glm::cross(tangent, axis);
  }
  normal = glm::normalize(normal);
  frames[0] = makeFrame(tangent, normal);
  for (std::size_t j = 1; j < skeleton.size(); ++j) {
    const glm::vec3 v1 = skeleton[j] - skeleton[j - 1];
    const float c1 = glm::dot(v1, v1);
    const glm::vec3 nextTangent = tangentAt(skeleton, j);
    glm::vec3 reflectedNormal = normal;
    glm::vec3 reflectedTangent = tangent;
    if (c1 > 1e-20f) {
      reflectedNormal = normal - (2.0f / c1) * glm::dot(v1, normal) * v1;
      reflectedTangent = tangent - (2.0f / c1) * glm::dot(v1, tangent) * v1;
    }
    const glm::vec3 v2 = nextTangent - reflectedTangent;
    const float c2 = glm::dot(v2, v2);
    glm::vec3 nextNormal = c2 > 1e-20f ? reflectedNormal - (2.0f / c2) * glm::dot(v2, reflectedNormal) * v2 : reflectedNormal;
    nextNormal = glm::normalize(nextNormal - glm::dot(nextNormal, nextTangent) * nextTangent);
    tangent = nextTangent;
    normal = nextNormal;
    frames[j] = makeFrame(tangent, normal);
  }
  return frames;
}

std::vector<std::uint32_t> followedSkeletonPoints(std::span<const glm::vec3> skeleton, std::span<const glm::vec3> strand) {
  const std::vector<float> skeletonAt = lengthFractions(skeleton);
  const std::vector<float> strandAt = lengthFractions(strand);
  std::vector<std::uint32_t> followed(strand.size(), 0);
  std::size_t s = 0;
  for (std::size_t j = 1; j < strand.size(); ++j) {
    // Both fractions grow along their strands, so the followed point never moves back.
    while (s + 1 < skeleton.size() &&
           std::abs(skeletonAt[s + 1] - strandAt[j]) <= std::abs(skeletonAt[s] - strandAt[j]))
      ++s;
    followed[j] = static_cast<std::uint32_t>(s);
  }
  return followed;
}

std::vector<glm::vec4> explicitOffsets(std::span<const glm::vec3> skeleton, std::span<const gpu::FrameGpu> frames,
                                       std::span<const glm::vec3> strand) {
  const std::vector<std::uint32_t> followed = followedSkeletonPoints(skeleton, strand);
  std::vector<glm::vec4> offsets(strand.size());
  offsets[0] = glm::vec4(strand[0], 0.0f);
  for (std::size_t j = 1; j < strand.size(); ++j) {
    const std::uint32_t s = followed[j];
    const gpu::FrameGpu& f = frames[s];
    const glm::vec3 d = strand[j] - skeleton[s];
    offsets[j] = glm::vec4(glm::dot(d, glm::vec3(f.normal)), glm::dot(d, glm::vec3(f.binormal)),
                           glm::dot(d, glm::vec3(f.tangent)), static_cast<float>(s));
  }
  return offsets;
}

} // namespace hs::compute
