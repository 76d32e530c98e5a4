// The head's convex stand-in (Occluder.h): found inside the built-in head's drawn mesh and clear of
// every triangle, hiding only what the mesh hides, as big as a cranium; none for an open mesh; and
// the box's largest ellipsoid found in a box.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "Head.h"
#include "Occluder.h"

namespace hs::test {
namespace {

using compute::Ellipsoid;
using compute::Mesh;

// Axis-aligned box [0,sx]x[0,sy]x[0,sz], wound counter-clockwise seen from outside.
Mesh box(glm::vec3 size) {
  Mesh m;
  for (int i = 0; i < 8; ++i)
    m.positions.emplace_back(size.x * static_cast<float>(i & 1), size.y * static_cast<float>((i >> 1) & 1),
                             size.z * static_cast<float>((i >> 2) & 1));
  m.indices = {0, 2, 3, 0, 3, 1, 4, 5, 7, 4, 7, 6, 0, 1, 5, 0, 5, 4,
               2, 6, 7, 2, 7, 3, 0, 4, 6, 0, 6, 2, 1, 3, 7, 1, 7, 5};
  return m;
}

// Where the ray from `eye` toward `p` enters the ellipsoid (a distance along the unit direction), if it does.
std::optional<float> entry(const Ellipsoid& e, glm::vec3 eye, glm::vec3 dir) {
  const glm::vec3 o = (eye - e.center) / e.radii, d = dir / e.radii;
  const float a = glm::dot(d, d), b = glm::dot(o, d), c = glm::dot(o, o) - 1.0f;
  const float disc = b * b - a * c;
  if (disc < 0.0f) return std::nullopt;
  const float t = (-b - std::sqrt(disc)) / a;
  return t > 0.0f ? std::optional<float>(t) : std::nullopt;
}

TEST(Occluder, ABoxHoldsTheEllipsoidThatTouchesItsSides) {
  const Mesh m = box(glm::vec3(2.0f, 1.0f, 1.0f));
  ASSERT_TRUE(compute::enclosesVolume(m));
  const auto e = compute::inscribedEllipsoid(m);
  ASSERT_TRUE(e.has_value());
  EXPECT_NEAR(e->center.x, 1.0f, 0.02f);
  EXPECT_NEAR(e->center.y, 0.5f, 0.02f);
  EXPECT_NEAR(e->center.z, 0.5f, 0.02f);
  // The largest: semi-axes 1, 1/2, 1/2 (the search gets within a few per cent).
  EXPECT_NEAR(e->radii.x, 1.0f, 0.05f);
  EXPECT_NEAR(e->radii.y, 0.5f, 0.03f);
  EXPECT_NEAR(e->radii.z, 0.5f, 0.03f);
  EXPECT_GE(compute::clearScale(m, e->center, e->radii), 1.0f);
}

TEST(Occluder, AnOpenMeshHasNone) {
  Mesh m = box(glm::vec3(1.0f));
  m.indices.resize(m.indices.size() - 3); // one triangle gone: a hole
  EXPECT_FALSE(compute::enclosesVolume(m));
  EXPECT_FALSE(compute::inscribedEllipsoid(m).has_value());
  Mesh flipped = box(glm::vec3(1.0f));
  std::swap(flipped.indices[0], flipped.indices[1]); // one triangle wound against the rest
  EXPECT_FALSE(compute::enclosesVolume(flipped));
}

TEST(Occluder, TheBuiltInHeadHidesWhatItsEllipsoidHides) {
  const auto head = compute::makeProceduralHead();
  const Mesh drawn = head->mesh().simplified(10000); // as HairRenderer draws it
  ASSERT_TRUE(compute::enclosesVolume(drawn));
  const auto start = std::chrono::steady_clock::now();
  const auto e = compute::inscribedEllipsoid(drawn);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_TRUE(e.has_value());
  std::printf("[ measured ] built-in head (%zu triangles drawn): ellipsoid at (%.3f, %.3f, %.3f), semi-axes %.3f, %.3f, "
              "%.3f m (skull radius %.3f m), found in %.3f s\n",
              drawn.triangleCount(), e->center.x, e->center.y, e->center.z, e->radii.x, e->radii.y, e->radii.z,
              head->skull().radius, seconds);
  EXPECT_GE(compute::clearScale(drawn, e->center, e->radii), 1.0f) << "clear of every triangle";
  // As big as a cranium: the skull's radius along each axis, to within a third.
  const float skull = head->skull().radius;
  for (int axis = 0; axis < 3; ++axis) EXPECT_GT(e->radii[axis], 0.66f * skull) << "axis " << axis;
  EXPECT_LT(head->signedDistance(e->center), -0.5f * skull) << "deep inside the head";

  // From eyes all around, every ray that meets the ellipsoid meets the drawn mesh first.
  std::mt19937 random(7);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  const compute::MeshBvh bvh(drawn);
  int hits = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    glm::vec3 eye(unit(random), unit(random), unit(random));
    eye = e->center + glm::normalize(eye) * (0.35f + 0.3f * std::abs(unit(random)));
    const glm::vec3 aim = e->center + e->radii * glm::vec3(unit(random), unit(random), unit(random));
    const glm::vec3 dir = glm::normalize(aim - eye);
    const auto into = entry(*e, eye, dir);
    if (!into) continue;
    ++hits;
    const auto surface = bvh.raycast(eye, dir);
    ASSERT_TRUE(surface.has_value()) << "trial " << trial;
    EXPECT_LT(surface->t, *into) << "trial " << trial;
  }
  EXPECT_GT(hits, 1000);
}

} // namespace
} // namespace hs::test
