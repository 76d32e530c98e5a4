// Mesh queries on shapes whose answers are known by hand: a unit cube's bounds, normals and the
// ray casts capture relies on.
#include <gtest/gtest.h>

#include "Mesh.h"

using hs::compute::Mesh;

namespace {

// Axis-aligned cube [0,1]^3, wound counter-clockwise seen from outside.
Mesh unitCube() {
  Mesh m;
  for (int i = 0; i < 8; ++i) {
    m.positions.emplace_back(static_cast<float>(i & 1), static_cast<float>((i >> 1) & 1), static_cast<float>((i >> 2) & 1));
  }
  m.indices = {0, 2, 3, 0, 3, 1, // z = 0
               4, 5, 7, 4, 7, 6, // z = 1
               0, 1, 5, 0, 5, 4, // y = 0
               2, 6, 7, 2, 7, 3, // y = 1
               0, 4, 6, 0, 6, 2, // x = 0
               1, 3, 7, 1, 7, 5}; // x = 1
  return m;
}

} // namespace

TEST(Mesh, BoundsOfCube) {
  const Mesh m = unitCube();
  const auto b = m.bounds();
  EXPECT_EQ(b.min, glm::vec3(0.0f));
  EXPECT_EQ(b.max, glm::vec3(1.0f));
  EXPECT_EQ(b.center(), glm::vec3(0.5f));
  EXPECT_EQ(m.triangleCount(), 12u);
}

TEST(Mesh, BoundsOfEmptyMeshIsZero) {
  const Mesh m;
  EXPECT_EQ(m.bounds().min, glm::vec3(0.0f));
  EXPECT_EQ(m.bounds().max, glm::vec3(0.0f));
}

TEST(Mesh, ComputedNormalsAreUnitAndPointOutward) {
  Mesh m = unitCube();
  m.computeNormals();
  ASSERT_EQ(m.normals.size(), m.positions.size());
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    EXPECT_NEAR(glm::length(m.normals[i]), 1.0f, 1e-5f);
    EXPECT_GT(glm::dot(m.normals[i], m.positions[i] - glm::vec3(0.5f)), 0.5f) << "vertex " << i;
  }
}

TEST(Mesh, ComputedNormalsAreAreaWeighted) {
  // A big triangle in z=0 and a tiny one tilted up share vertex 0: the big one dominates.
  Mesh m;
  m.positions = {{0, 0, 0}, {10, 0, 0}, {0, 10, 0}, {0, -0.1f, 0}, {0, 0, 0.1f}};
  m.indices = {0, 1, 2, 0, 4, 3};
  m.computeNormals();
  EXPECT_GT(m.normals[0].z, 0.99f);
  // An unused vertex still gets a unit normal.
  EXPECT_NEAR(glm::length(m.normals[4]), 1.0f, 1e-5f);
}

TEST(Mesh, RaycastFindsNearestHit) {
  const Mesh m = unitCube();
  const auto hit = m.raycast({0.25f, 0.5f, 5.0f}, {0.0f, 0.0f, -2.0f});
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, 4.0f, 1e-5f);
  EXPECT_NEAR(hit->position.z, 1.0f, 1e-5f);
  EXPECT_NEAR(hit->position.x, 0.25f, 1e-5f);
  EXPECT_NEAR(hit->normal.z, 1.0f, 1e-5f);
}

TEST(Mesh, RaycastFromInsideHitsFarWallWithNormalFacingOrigin) {
  const Mesh m = unitCube();
  const auto hit = m.raycast({0.5f, 0.5f, 0.5f}, {1.0f, 0.0f, 0.0f});
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, 0.5f, 1e-5f);
  EXPECT_NEAR(hit->normal.x, -1.0f, 1e-5f);
}

TEST(Mesh, RaycastMisses) {
  const Mesh m = unitCube();
  EXPECT_FALSE(m.raycast({2.0f, 2.0f, 5.0f}, {0.0f, 0.0f, -1.0f}));
  EXPECT_FALSE(m.raycast({0.5f, 0.5f, 5.0f}, {0.0f, 0.0f, 1.0f})) << "the cube is behind the ray";
  EXPECT_FALSE(m.raycast({0.5f, 0.5f, 5.0f}, {0.0f, 0.0f, 0.0f})) << "zero direction";
}
