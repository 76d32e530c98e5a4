// A bounding volume hierarchy over a mesh's triangles, for ray casts at interactive rates: the live
// wisp re-captures its whole stroke every frame a pen moves, and a stroke near the head casts a ray
// per control point into a head of 100,000 triangles (Head::raycast).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "Mesh.h"

namespace hs::compute {

class MeshBvh {
public:
  // Leaves hold at most this many triangles.
  static constexpr std::uint32_t kLeafTriangles = 4;

  // Over `mesh`'s triangles (finite positions); keeps a reference to the mesh, which must outlive
  // the hierarchy.
  explicit MeshBvh(const Mesh& mesh);

  // Exactly Mesh::raycast: the nearest hit, the lowest-numbered triangle among equally near ones,
  // from the same triangle test, visiting only the boxes the ray enters before its nearest hit yet.
  std::optional<RayHit> raycast(glm::vec3 origin, glm::vec3 direction) const;

  std::size_t nodeCount() const { return mNodes.size(); }

private:
  struct Node {
    glm::vec3 min{0.0f};
    glm::vec3 max{0.0f};
    std::uint32_t first = 0; // a leaf's first entry of mTriangles, an inner node's second child
    std::uint32_t count = 0; // a leaf's triangles; 0 for an inner node, whose first child follows it
  };

  std::uint32_t build(std::uint32_t begin, std::uint32_t end, const std::vector<glm::vec3>& centroids);

  const Mesh& mMesh;
  std::vector<Node> mNodes;
  std::vector<std::uint32_t> mTriangles; // triangle numbers, leaf by leaf
};

} // namespace hs::compute
