// MeshBvh against the brute-force Mesh::raycast it stands in for: the same hit, bit for bit, for
// rays from everywhere around the built-in head (grazing ones, ones from inside, ones that miss).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <thread>
#include <vector>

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

TEST(MeshBvh, ThroughARidgeTheLowerTriangleAsTheBruteForceCast) {
  // Two faces of a ridge share the edge along x at y = z = 0; a ray straight down onto the edge
  // hits both at the same distance, and the brute-force cast keeps the first face (its normal
  // tells which). Small triangles below the ridge, between the two faces' centroids, put the faces
  // in different leaves, so the tie is decided across the hierarchy.
  for (const bool firstIsPlusY : {true, false}) {
    compute::Mesh mesh;
    const float side = firstIsPlusY ? 1.0f : -1.0f;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0.5f, 10.0f * side, -1.0f}, {0.5f, -10.0f * side, -1.0f}};
    mesh.indices = {0, 1, 2};
    for (int k = 0; k < 32; ++k) { // fillers at z = -5, y from -3 to 3
      const auto base = static_cast<std::uint32_t>(mesh.positions.size());
      const float y = -3.0f + 6.0f * static_cast<float>(k) / 31.0f;
      mesh.positions.insert(mesh.positions.end(), {{0.4f, y, -5.0f}, {0.6f, y, -5.0f}, {0.5f, y + 0.1f, -5.0f}});
      mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2});
    }
    mesh.indices.insert(mesh.indices.end(), {0, 1, 3}); // the second face, last
    const compute::MeshBvh bvh(mesh);
    ASSERT_GT(bvh.nodeCount(), 3u);
    const glm::vec3 origin(0.5f, 0.0f, 2.0f), down(0.0f, 0.0f, -1.0f);
    const auto expected = mesh.raycast(origin, down);
    ASSERT_TRUE(expected);
    EXPECT_EQ(expected->t, 2.0f);
    EXPECT_GT(expected->normal.y * side, 0.0f) << "the brute-force cast keeps the first face";
    expectSameHit(bvh.raycast(origin, down), expected, firstIsPlusY ? "first face toward +y" : "first face toward -y");
  }
}

TEST(MeshBvh, DegenerateInputs) {
  compute::Mesh square;
  square.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  square.indices = {0, 1, 2, 0, 2, 3};
  const compute::MeshBvh bvh(square);
  EXPECT_FALSE(bvh.raycast({2.0f, 2.0f, 1.0f}, {0.0f, 0.0f, -1.0f}));
  EXPECT_FALSE(bvh.raycast({0.5f, 0.5f, 1.0f}, {0.0f, 0.0f, 0.0f})) << "zero direction";
  EXPECT_FALSE(bvh.raycast({0.5f, 0.5f, 1.0f}, {0.0f, 0.0f, 1.0f})) << "the square is behind the ray";
  expectSameHit(bvh.raycast({0.3f, 0.6f, 1.0f}, {0.0f, 0.0f, -3.0f}), square.raycast({0.3f, 0.6f, 1.0f}, {0.0f, 0.0f, -3.0f}),
                "not a unit direction");
  const compute::Mesh empty;
  EXPECT_FALSE(compute::MeshBvh(empty).raycast({0.0f, 0.0f, 1.0f}, {0.0f, 0.0f, -1.0f}));
  // Every centroid in one place: one leaf, however many triangles.
  compute::Mesh stacked;
  for (std::uint32_t k = 0; k < 12; ++k) {
    stacked.positions.insert(stacked.positions.end(), {{-1, -1, 0}, {1, -1, 0}, {0, 2, 0}});
    stacked.indices.insert(stacked.indices.end(), {3 * k, 3 * k + 1, 3 * k + 2});
  }
  const compute::MeshBvh one(stacked);
  EXPECT_EQ(one.nodeCount(), 1u);
  expectSameHit(one.raycast({0.1f, 0.1f, 1.0f}, {0.0f, 0.0f, -1.0f}), stacked.raycast({0.1f, 0.1f, 1.0f}, {0.0f, 0.0f, -1.0f}),
                "stacked");
}

TEST(MeshBvh, TheHeadsCastFromManyThreadsAtOnce) {
  // Head::raycast builds its hierarchy on the first cast, whichever thread makes it.
  const auto head = compute::makeProceduralHead();
  const glm::vec3 centre = head->mesh().bounds().center();
  const glm::vec3 origin = centre + glm::vec3(0.0f, 0.0f, 1.0f);
  const auto expected = head->mesh().raycast(origin, centre - origin);
  ASSERT_TRUE(expected);
  std::vector<std::optional<compute::RayHit>> got(4);
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < got.size(); ++i)
    threads.emplace_back([&, i] { got[i] = head->raycast(origin, centre - origin); });
  for (std::thread& t : threads) t.join();
  for (const auto& hit : got) expectSameHit(hit, expected, "a thread's cast");
}

} // namespace
} // namespace hs::test
