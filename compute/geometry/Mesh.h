// Triangle mesh of a head, in scene units, as loaded or generated; drawn by the renderer and used by
// capture for depth (ray casts).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

namespace hs::compute {

struct Bounds {
  glm::vec3 min{0.0f};
  glm::vec3 max{0.0f};
  glm::vec3 center() const { return 0.5f * (min + max); }
  glm::vec3 extent() const { return max - min; }
};

struct RayHit {
  float t = 0.0f;        // distance along the (unit) ray direction
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f}; // geometric normal of the hit triangle, facing the ray origin's side
};

struct Mesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals; // per vertex, unit; same size as positions
  std::vector<std::uint32_t> indices; // triangle list

  std::size_t triangleCount() const { return indices.size() / 3; }
  Bounds bounds() const;
  // Smooth per-vertex normals from the triangles (area weighted); replaces `normals`.
  void computeNormals();
  // Nearest hit of a ray with the triangles, the lowest-numbered triangle among equally near ones
  // (brute force: the statement MeshBvh is tested against; Head::raycast is the fast one).
  std::optional<RayHit> raycast(glm::vec3 origin, glm::vec3 direction) const;
  // Distance along the unit direction `dir` to triangle `triangle` (Möller–Trumbore, two-sided:
  // heads from files are not reliably wound), when the ray hits it ahead of its origin.
  std::optional<float> rayTriangle(std::size_t triangle, glm::vec3 origin, glm::vec3 dir) const;
  // The hit at distance t along the unit direction `dir` on triangle `triangle`.
  RayHit hitOn(std::size_t triangle, glm::vec3 origin, glm::vec3 dir, float t) const;
  // The same surface in at most `maxTriangles` triangles, for drawing: vertex clustering on the
  // finest cubic grid over the bounds that gets under the count. Each cell's vertices merge into
  // their mean, with the mean of their normals; triangles keep their winding, and those whose
  // corners merged into fewer than three cells are dropped, so a closed surface stays one whose
  // every edge is run as often one way as the other (compute::enclosesVolume). Every output
  // vertex is the mean of input vertices in one cell, so it lies within a cell diagonal of them.
  Mesh simplified(std::size_t maxTriangles) const;
};

} // namespace hs::compute
