// MeshBvh: built top down, each node's triangles split at the median of their centroids along the
// node's longest side; cast depth first, the nearer child first, skipping every box the ray enters
// past its nearest hit so far.
#include "MeshBvh.h"

#include <algorithm>
#include <array>
#include <limits>
#include <stdexcept>

namespace hs::compute {

MeshBvh::MeshBvh(const Mesh& mesh) : mMesh(mesh) {
  const std::size_t triangles = mesh.triangleCount();
  if (triangles == 0) return;
  std::vector<glm::vec3> centroids(triangles);
  mTriangles.resize(triangles);
  for (std::uint32_t t = 0; t < triangles; ++t) {
    const std::uint32_t* corner = &mesh.indices[3 * std::size_t{t}];
    centroids[t] = (mesh.positions[corner[0]] + mesh.positions[corner[1]] + mesh.positions[corner[2]]) / 3.0f;
    mTriangles[t] = t;
  }
  mNodes.reserve(2 * triangles);
  build(0, static_cast<std::uint32_t>(triangles), centroids);
}

std::uint32_t MeshBvh::build(std::uint32_t begin, std::uint32_t end, const std::vector<glm::vec3>& centroids) {
  const auto index = static_cast<std::uint32_t>(mNodes.size());
  mNodes.emplace_back();
  glm::vec3 lo(std::numeric_limits<float>::infinity()), hi(-std::numeric_limits<float>::infinity());
  glm::vec3 centreLo = lo, centreHi = hi;
  for (std::uint32_t i = begin; i < end; ++i) {
    const std::uint32_t* corner = &mMesh.indices[3 * std::size_t{mTriangles[i]}];
    for (int k = 0; k < 3; ++k) {
      lo = glm::min(lo, mMesh.positions[corner[k]]);
      hi = glm::max(hi, mMesh.positions[corner[k]]);
    }
    centreLo = glm::min(centreLo, centroids[mTriangles[i]]);
    centreHi = glm::max(centreHi, centroids[mTriangles[i]]);
  }
  // Padded by a little of its size: a ray through a triangle on the box's face enters the box
  // however the slab test rounds.
  const glm::vec3 pad = 1e-5f * (hi - lo) + glm::vec3(1e-7f);
  mNodes[index].min = lo - pad;
  mNodes[index].max = hi + pad;
  const glm::vec3 spread = centreHi - centreLo;
  if (end - begin <= kLeafTriangles || !(std::max({spread.x, spread.y, spread.z}) > 0.0f)) {
    mNodes[index].first = begin;
    mNodes[index].count = end - begin;
    return index;
  }
  const int axis = spread.x >= spread.y && spread.x >= spread.z ? 0 : (spread.y >= spread.z ? 1 : 2);
  const std::uint32_t middle = begin + (end - begin) / 2;
  std::nth_element(mTriangles.begin() + begin, mTriangles.begin() + middle, mTriangles.begin() + end,
                   [&](std::uint32_t a, std::uint32_t b) { return centroids[a][axis] < centroids[b][axis]; });
  build(begin, middle, centroids); // the first child, right after this node
  const std::uint32_t second = build(middle, end, centroids);
  mNodes[index].first = second;
  return index;
}

namespace {
// Where the ray enters the box (0 when it starts inside), or infinity when it misses it; `inverse`
// is 1 / direction per axis (infinite on an axis the ray does not move along).
float entry(glm::vec3 min, glm::vec3 max, glm::vec3 origin, glm::vec3 inverse) {
  float near = 0.0f, far = std::numeric_limits<float>::infinity();
  for (int k = 0; k < 3; ++k) {
    float a = (min[k] - origin[k]) * inverse[k];
    float b = (max[k] - origin[k]) * inverse[k];
    if (a > b) std::swap(a, b);
    // 0 * infinity (the origin on a slab's plane, the ray parallel to it) is NaN: such a slab holds
    // the ray on its boundary, which counts as inside.
    if (a == a) near = std::max(near, a);
    if (b == b) far = std::min(far, b);
  }
  return near <= far ? near : std::numeric_limits<float>::infinity();
}
} // namespace

std::optional<RayHit> MeshBvh::raycast(glm::vec3 origin, glm::vec3 direction) const {
  const float dirLength = glm::length(direction);
  if (!(dirLength > 0.0f) || mNodes.empty()) return std::nullopt;
  const glm::vec3 dir = direction / dirLength;
  const glm::vec3 inverse = 1.0f / dir;
  float bestT = std::numeric_limits<float>::infinity();
  std::uint32_t best = std::numeric_limits<std::uint32_t>::max();

  std::array<std::uint32_t, 64> stack{};
  std::size_t depth = 0;
  stack[depth++] = 0;
  while (depth > 0) {
    const Node& node = mNodes[stack[--depth]];
    // A box entered at the nearest hit so far may hold a lower-numbered triangle as near, and the
    // box's entry and a triangle's distance round differently: boxes are skipped only past a slack.
    const float enters = entry(node.min, node.max, origin, inverse);
    if (enters == std::numeric_limits<float>::infinity() || enters > bestT * (1.0f + 1e-5f)) continue;
    if (node.count > 0) {
      for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
        const std::uint32_t triangle = mTriangles[i];
        const std::optional<float> t = mMesh.rayTriangle(triangle, origin, dir);
        if (t && (*t < bestT || (*t == bestT && triangle < best))) bestT = *t, best = triangle;
      }
      continue;
    }
    // The nearer child is searched first: pushed last.
    const std::uint32_t first = static_cast<std::uint32_t>(&node - mNodes.data()) + 1;
    const std::uint32_t second = node.first;
    const float firstEntry = entry(mNodes[first].min, mNodes[first].max, origin, inverse);
    const float secondEntry = entry(mNodes[second].min, mNodes[second].max, origin, inverse);
    if (depth + 2 > stack.size()) throw std::logic_error("MeshBvh: deeper than its stack");
    if (firstEntry <= secondEntry) {
      stack[depth++] = second;
      stack[depth++] = first;
    } else {
      stack[depth++] = first;
      stack[depth++] = second;
    }
  }
  if (best == std::numeric_limits<std::uint32_t>::max()) return std::nullopt;
  return mMesh.hitOn(best, origin, dir, bestT);
}

} // namespace hs::compute
