// MeshBvh against the brute-force Mesh::raycast it stands in for: the same hit, bit for bit, for
// rays from everywhere around the built-in head (grazing ones, ones from inside, ones that miss).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "Head.h"
#include "MeshBvh.h"

namespace hs::test {
namespace {

void expectSameHit(const std::optional<compute::RayHit>& got, const std::optional<compute::RayHit>& expected,
                   const std::string& what) {
  ASSERT_EQ(got.has_value(), expected.has_value()) << what;
  if (!expected) return;
  EXPECT_EQ(got->t, expected->t) << what;
  EXPECT_EQ(got->position, expected->position) << what;
  EXPECT_EQ(got->normal, expected->normal) << what;
}

TEST(MeshBvh, CastsAsTheBruteForceCastOverTheBuiltInHead) {
  const auto head = compute::makeProceduralHead();
  const compute::Mesh& mesh = head->mesh();
  const compute::MeshBvh bvh(mesh);
  EXPECT_GT(bvh.nodeCount(), mesh.triangleCount() / compute::MeshBvh::kLeafTriangles);
  const compute::Bounds box = mesh.bounds();
  const glm::vec3 centre = box.center();
  const float size = glm::length(box.extent());
  std::mt19937 random(2008u);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  const auto direction = [&] {
    glm::vec3 d(unit(random), unit(random), unit(random));
    return glm::length(d) > 1e-3f ? d : glm::vec3(0.0f, 0.0f, 1.0f);
  };
  int hits = 0, misses = 0;
  for (int i = 0; i < 600; ++i) {
    // From around the head toward a point near it (mostly hits), from inside the head outward, and
    // toward anywhere (many misses).
    const glm::vec3 origin = centre + size * (i % 3 == 1 ? 0.05f : 1.5f) * direction();
    const glm::vec3 toward = i % 3 == 0 ? centre + 0.4f * size * direction() - origin : direction();
    const auto expected = mesh.raycast(origin, toward);
    expectSameHit(bvh.raycast(origin, toward), expected, "ray " + std::to_string(i));
    (expected ? hits : misses) += 1;
  }
  EXPECT_GT(hits, 200);
  EXPECT_GT(misses, 50);
}

TEST(MeshBvh, ThroughASharedEdgeTheLowerTriangleAsTheBruteForceCast) {
  // Two triangles of a square sharing the diagonal: a ray through the diagonal hits both at the same
  // distance, and the brute-force cast keeps the first.
  compute::Mesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  mesh.indices = {0, 1, 2, 0, 2, 3};
  const compute::MeshBvh bvh(mesh);
  for (const glm::vec3 origin : {glm::vec3(0.5f, 0.5f, 2.0f), glm::vec3(0.25f, 0.25f, -1.0f), glm::vec3(0.8f, 0.3f, 1.0f)}) {
    const glm::vec3 down(0.0f, 0.0f, origin.z > 0.0f ? -1.0f : 1.0f);
    expectSameHit(bvh.raycast(origin, down), mesh.raycast(origin, down), "square");
  }
  EXPECT_FALSE(bvh.raycast({2.0f, 2.0f, 1.0f}, {0.0f, 0.0f, -1.0f}));
  EXPECT_FALSE(bvh.raycast({0.5f, 0.5f, 1.0f}, {0.0f, 0.0f, 0.0f})) << "zero direction";
  const compute::Mesh empty;
  EXPECT_FALSE(compute::MeshBvh(empty).raycast({0.0f, 0.0f, 1.0f}, {0.0f, 0.0f, -1.0f}));
}

} // namespace
} // namespace hs::test
