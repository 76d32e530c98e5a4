// Mesh queries: bounds, area-weighted vertex normals, a brute-force ray cast and its triangle test
// (MeshBvh casts the same test through a hierarchy).
#include "Mesh.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>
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

std::optional<float> Mesh::rayTriangle(std::size_t triangle, glm::vec3 origin, glm::vec3 dir) const {
  const std::size_t i = 3 * triangle;
  const glm::vec3 p0 = positions[indices[i]];
  const glm::vec3 e1 = positions[indices[i + 1]] - p0;
  const glm::vec3 e2 = positions[indices[i + 2]] - p0;
  const glm::vec3 pv = glm::cross(dir, e2);
  const float det = glm::dot(e1, pv);
  if (std::abs(det) < 1e-20f) return std::nullopt;
  const float invDet = 1.0f / det;
  const glm::vec3 tv = origin - p0;
  const float u = glm::dot(tv, pv) * invDet;
  if (u < 0.0f || u > 1.0f) return std::nullopt;
  const glm::vec3 qv = glm::cross(tv, e1);
  const float v = glm::dot(dir, qv) * invDet;
  if (v < 0.0f || u + v > 1.0f) return std::nullopt;
  const float t = glm::dot(e2, qv) * invDet;
  if (!(t > 0.0f)) return std::nullopt;
  return t;
}

RayHit Mesh::hitOn(std::size_t triangle, glm::vec3 origin, glm::vec3 dir, float t) const {
  const std::size_t i = 3 * triangle;
  const glm::vec3 p0 = positions[indices[i]];
  const glm::vec3 p1 = positions[indices[i + 1]];
  const glm::vec3 p2 = positions[indices[i + 2]];
  glm::vec3 n = glm::normalize(glm::cross(p1 - p0, p2 - p0));
  if (glm::dot(n, dir) > 0.0f) n = -n;
  RayHit hit;
  hit.t = t;
  hit.position = origin + t * dir;
  hit.normal = n;
  return hit;
}

std::optional<RayHit> Mesh::raycast(glm::vec3 origin, glm::vec3 direction) const {
  const float dirLength = glm::length(direction);
  if (!(dirLength > 0.0f)) return std::nullopt;
  const glm::vec3 dir = direction / dirLength;
  float bestT = std::numeric_limits<float>::infinity();
  std::optional<std::size_t> best;
  for (std::size_t triangle = 0; triangle < triangleCount(); ++triangle) {
    const std::optional<float> t = rayTriangle(triangle, origin, dir);
    if (t && *t < bestT) bestT = *t, best = triangle;
  }
  if (!best) return std::nullopt;
  return hitOn(*best, origin, dir, bestT);
}

} // namespace hs::compute

namespace hs::compute {

namespace {

// One vertex-clustering pass at `cells` cells along the longest side of the bounds.
Mesh clustered(const Mesh& mesh, int cells) {
  const Bounds b = mesh.bounds();
  const glm::vec3 extent = glm::max(b.extent(), glm::vec3(1e-12f));
  const float cell = std::max({extent.x, extent.y, extent.z}) / static_cast<float>(cells);
  const glm::ivec3 dims = glm::max(glm::ivec3(glm::ceil(extent / cell)), glm::ivec3(1));
  const auto cellOf = [&](glm::vec3 p) {
    const glm::ivec3 c = glm::clamp(glm::ivec3((p - b.min) / cell), glm::ivec3(0), dims - 1);
    return (static_cast<std::uint64_t>(c.z) * dims.y + c.y) * dims.x + c.x;
  };

  Mesh out;
  std::unordered_map<std::uint64_t, std::uint32_t> vertexOfCell;
  std::vector<std::uint32_t> remap(mesh.positions.size());
  std::vector<float> members;
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const auto [it, added] = vertexOfCell.try_emplace(cellOf(mesh.positions[i]),
                                                      static_cast<std::uint32_t>(out.positions.size()));
    if (added) {
      out.positions.emplace_back(0.0f);
      out.normals.emplace_back(0.0f);
      members.push_back(0.0f);
    }
    remap[i] = it->second;
    out.positions[it->second] += mesh.positions[i];
    if (i < mesh.normals.size()) out.normals[it->second] += mesh.normals[i];
    members[it->second] += 1.0f;
  }
  for (std::size_t v = 0; v < out.positions.size(); ++v) {
    out.positions[v] /= members[v];
    const float len = glm::length(out.normals[v]);
    out.normals[v] = len > 0.0f ? out.normals[v] / len : glm::vec3(0.0f, 1.0f, 0.0f);
  }

  for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    const std::uint32_t a = remap[mesh.indices[i]], c = remap[mesh.indices[i + 1]], e = remap[mesh.indices[i + 2]];
    // A triangle whose corners merged runs each of its remaining edges once each way: dropping it
    // leaves every edge run as often one way as the other, as on the closed surface it came from.
    // A triangle that repeats another stays, for the same reason.
    if (a == c || c == e || e == a) continue;
    out.indices.insert(out.indices.end(), {a, c, e});
  }
  if (mesh.normals.size() != mesh.positions.size()) out.computeNormals();
  return out;
}

} // namespace

Mesh Mesh::simplified(std::size_t maxTriangles) const {
  if (triangleCount() <= maxTriangles) return *this;
  // A closed surface on an n-cell grid has a few times n^2 triangles: start at n^2 = maxTriangles,
  // which is too fine, and coarsen until the result fits.
  int cells = std::max(2, static_cast<int>(std::sqrt(static_cast<double>(maxTriangles))));
  for (;; cells = std::max(1, static_cast<int>(cells * 0.9))) {
    Mesh out = clustered(*this, cells);
    if (out.triangleCount() <= maxTriangles || cells == 1) return out;
  }
}

} // namespace hs::compute
