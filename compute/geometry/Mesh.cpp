// Mesh queries: bounds, area-weighted vertex normals and a brute-force ray cast. Capture casts a
// handful of rays per stroke, so a acceleration structure would buy nothing measurable.
#include "Mesh.h"

#include <cmath>
#include <limits>

namespace hs::compute {

Bounds Mesh::bounds() const {
  Bounds b;
  if (positions.empty()) {
    return b;
  }
  b.min = b.max = positions.front();
  for (const glm::vec3& p : positions) {
    b.min = glm::min(b.min, p);
    b.max = glm::max(b.max, p);
  }
  return b;
}

void Mesh::computeNormals() {
  // The unnormalised cross product is twice the triangle area, so summing it weights by area.
  std::vector<glm::vec3> sum(positions.size(), glm::vec3(0.0f));
  for (std::size_t i = 0; i + 2 < indices.size(); i += 3) {
    const std::uint32_t a = indices[i];
    const std::uint32_t b = indices[i + 1];
    const std::uint32_t c = indices[i + 2];
    const glm::vec3 n = glm::cross(positions[b] - positions[a], positions[c] - positions[a]);
    sum[a] += n;
    sum[b] += n;
    sum[c] += n;
  }
  normals.resize(positions.size());
  for (std::size_t i = 0; i < sum.size(); ++i) {
    const float len = glm::length(sum[i]);
    // An unused or degenerate vertex still needs a unit normal for the renderer.
    normals[i] = len > 0.0f ? sum[i] / len : glm::vec3(0.0f, 1.0f, 0.0f);
  }
}

std::optional<RayHit> Mesh::raycast(glm::vec3 origin, glm::vec3 direction) const {
  const float dirLength = glm::length(direction);
  if (!(dirLength > 0.0f)) {
    return std::nullopt;
  }
  const glm::vec3 dir = direction / dirLength;
  float bestT = std::numeric_limits<float>::infinity();
  std::size_t bestTriangle = 0;
  bool found = false;
  for (std::size_t i = 0; i + 2 < indices.size(); i += 3) {
    // Möller–Trumbore, two-sided: heads from files are not reliably wound.
    const glm::vec3 p0 = positions[indices[i]];
    const glm::vec3 e1 = positions[indices[i + 1]] - p0;
    const glm::vec3 e2 = positions[indices[i + 2]] - p0;
    const glm::vec3 pv = glm::cross(dir, e2);
    const float det = glm::dot(e1, pv);
    if (std::abs(det) < 1e-20f) {
      continue;
    }
    const float invDet = 1.0f / det;
    const glm::vec3 tv = origin - p0;
    const float u = glm::dot(tv, pv) * invDet;
    if (u < 0.0f || u > 1.0f) {
      continue;
    }
    const glm::vec3 qv = glm::cross(tv, e1);
    const float v = glm::dot(dir, qv) * invDet;
    if (v < 0.0f || u + v > 1.0f) {
      continue;
    }
    const float t = glm::dot(e2, qv) * invDet;
    if (t > 0.0f && t < bestT) {
      bestT = t;
      bestTriangle = i;
      found = true;
    }
  }
  if (!found) {
    return std::nullopt;
  }
  const glm::vec3 p0 = positions[indices[bestTriangle]];
  const glm::vec3 p1 = positions[indices[bestTriangle + 1]];
  const glm::vec3 p2 = positions[indices[bestTriangle + 2]];
  glm::vec3 n = glm::normalize(glm::cross(p1 - p0, p2 - p0));
  if (glm::dot(n, dir) > 0.0f) {
    n = -n;
  }
  RayHit hit;
  hit.t = bestT;
  hit.position = origin + bestT * dir;
  hit.normal = n;
  return hit;
}

} // namespace hs::compute
