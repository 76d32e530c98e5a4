// The built-in head: proportions of a human head, a sign convention that agrees with the mesh,
// a mesh that lies on the field and faces out, and pushOutside.
#include <cmath>

#include <gtest/gtest.h>

#include "Head.h"

using namespace hs::compute;

namespace {

const Head& head() {
  static const std::unique_ptr<Head> h = makeProceduralHead();
  return *h;
}

// First surface point along the segment from `outside` to `towards`: a fine march for the sign
// change, then bisection.
glm::vec3 surfaceFrom(glm::vec3 outside, glm::vec3 towards) {
  const glm::vec3 d = towards - outside;
  constexpr int kSteps = 2000;
  float previous = 0.0f;
  for (int i = 1; i <= kSteps; ++i) {
    const float t = static_cast<float>(i) / kSteps;
    if (head().signedDistance(outside + t * d) < 0.0f) {
      float lo = previous;
      float hi = t;
      for (int k = 0; k < 30; ++k) {
        const float mid = 0.5f * (lo + hi);
        (head().signedDistance(outside + mid * d) < 0.0f ? hi : lo) = mid;
      }
      return outside + hi * d;
    }
    previous = t;
  }
  return towards;
}

} // namespace

TEST(ProceduralHead, DescriptionAndSkullFrame) {
  EXPECT_EQ(head().description(), "built-in head");
  const SkullFrame& s = head().skull();
  EXPECT_EQ(s.up, glm::vec3(0, 1, 0));
  EXPECT_EQ(s.front, glm::vec3(0, 0, 1));
  EXPECT_GT(s.radius, 0.08f);
  EXPECT_LT(s.radius, 0.10f);
  EXPECT_LT(head().signedDistance(s.center), -0.05f) << "skull centre deep inside";
}

TEST(ProceduralHead, ChinToCrownAbout24Centimetres) {
  const float crown = surfaceFrom({0.0f, 0.5f, 0.0f}, {0.0f, 0.0f, 0.0f}).y;
  // The chin: the lowest face point in front of the neck.
  const float chin = surfaceFrom({0.0f, -0.5f, 0.075f}, {0.0f, 0.0f, 0.075f}).y;
  EXPECT_NEAR(crown - chin, 0.24f, 0.015f) << "crown " << crown << " chin " << chin;
}

TEST(ProceduralHead, CraniumLongerFrontToBackThanWide) {
  const float y = head().skull().center.y + 0.03f;
  const float right = surfaceFrom({0.5f, y, 0.0f}, {0.0f, y, 0.0f}).x;
  const float back = surfaceFrom({0.0f, y, -0.5f}, {0.0f, y, 0.0f}).z;
  const float front = surfaceFrom({0.0f, y, 0.5f}, {0.0f, y, 0.0f}).z;
  EXPECT_GT(front - back, 2.0f * right * 1.1f);
}

TEST(ProceduralHead, FaceFeatures) {
  // The nose tip is the most forward point of the face; eye sockets are set back from the brow;
  // ears stand out from the sides; the neck continues below the head.
  const float noseZ = surfaceFrom({0.0f, -0.02f, 0.5f}, {0.0f, -0.02f, 0.0f}).z;
  const float browZ = surfaceFrom({0.031f, 0.034f, 0.5f}, {0.031f, 0.034f, 0.0f}).z;
  const float socketZ = surfaceFrom({0.048f, 0.012f, 0.5f}, {0.048f, 0.012f, 0.0f}).z;
  const float cheekZ = surfaceFrom({0.035f, -0.04f, 0.5f}, {0.035f, -0.04f, 0.0f}).z;
  EXPECT_GT(noseZ, browZ + 0.01f);
  EXPECT_GT(noseZ, cheekZ + 0.015f);
  EXPECT_GT(browZ, socketZ + 0.003f);
  const float earX = surfaceFrom({0.5f, 0.004f, -0.014f}, {0.0f, 0.004f, -0.014f}).x;
  const float templeX = surfaceFrom({0.5f, 0.06f, -0.014f}, {0.0f, 0.06f, -0.014f}).x;
  EXPECT_GT(earX, templeX + 0.006f) << "ears stand out of the side of the head";
  EXPECT_LT(head().signedDistance({0.0f, -0.15f, -0.025f}), -0.03f) << "neck";
  EXPECT_GT(head().signedDistance({0.0f, -0.25f, -0.025f}), 0.0f) << "the neck is cut off";
  EXPECT_GT(head().signedDistance({0.0f, -0.14f, 0.07f}), 0.0f) << "air under the chin";
}

TEST(ProceduralHead, MeshLiesOnTheFieldAndFacesOut) {
  const Mesh& m = head().mesh();
  ASSERT_GT(m.triangleCount(), 20000u);
  ASSERT_EQ(m.normals.size(), m.positions.size());
  for (std::size_t i = 0; i < m.positions.size(); i += 7) {
    ASSERT_NEAR(head().signedDistance(m.positions[i]), 0.0f, 2e-5f) << "vertex " << i;
    ASSERT_NEAR(glm::length(m.normals[i]), 1.0f, 1e-4f);
  }
  // Triangles are wound outward: the enclosed volume is positive and about a head's.
  double volume = 0.0;
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    volume += glm::dot(m.positions[m.indices[t]], glm::cross(m.positions[m.indices[t + 1]], m.positions[m.indices[t + 2]]));
  }
  volume /= 6.0;
  EXPECT_GT(volume, 0.003);
  EXPECT_LT(volume, 0.008);
}

// The drawn head: the same surface in at most 10k triangles, still closed enough to enclose the
// same volume, still wound outward (so back faces can be culled), its vertices near the field's
// zero set and their normals still pointing out.
TEST(ProceduralHead, SimplifiedMeshKeepsTheSurface) {
  const Mesh& full = head().mesh();
  const Mesh m = full.simplified(10000);
  ASSERT_LE(m.triangleCount(), 10000u);
  ASSERT_GT(m.triangleCount(), 5000u); // not coarser than it needs to be
  ASSERT_EQ(m.normals.size(), m.positions.size());
  const float cell = glm::length(full.bounds().extent()) / std::sqrt(static_cast<float>(m.triangleCount()));
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    ASSERT_LT(std::abs(head().signedDistance(m.positions[i])), cell) << "vertex " << i;
    ASSERT_NEAR(glm::length(m.normals[i]), 1.0f, 1e-4f);
    ASSERT_GT(glm::dot(m.normals[i], head().gradient(m.positions[i])), 0.0f) << "vertex " << i;
  }
  const auto volumeOf = [](const Mesh& mesh) {
    double volume = 0.0;
    for (std::size_t t = 0; t < mesh.indices.size(); t += 3)
      volume += glm::dot(mesh.positions[mesh.indices[t]],
                         glm::cross(mesh.positions[mesh.indices[t + 1]], mesh.positions[mesh.indices[t + 2]]));
    return volume / 6.0;
  };
  EXPECT_NEAR(volumeOf(m), volumeOf(full), 0.03 * volumeOf(full));
  // Already small enough: returned as it is.
  EXPECT_EQ(m.simplified(10000).indices, m.indices);
}

TEST(ProceduralHead, GradientPointsOut) {
  const glm::vec3 top = surfaceFrom({0.0f, 0.5f, 0.0f}, {0.0f, 0.0f, 0.0f});
  EXPECT_GT(head().gradient(top).y, 0.99f);
  const glm::vec3 back = surfaceFrom({0.0f, 0.05f, -0.5f}, {0.0f, 0.05f, 0.0f});
  EXPECT_LT(head().gradient(back).z, -0.95f);
  EXPECT_NEAR(glm::length(head().gradient({0.01f, 0.02f, 0.03f})), 1.0f, 1e-4f);
}

TEST(ProceduralHead, PushOutsideReachesTheMargin) {
  for (const glm::vec3 p : {glm::vec3(0.0f, 0.12f, 0.0f), glm::vec3(0.06f, 0.05f, -0.03f), glm::vec3(0.0f, 0.0f, -0.09f),
                            glm::vec3(0.0f, 0.2f, 0.0f)}) {
    const glm::vec3 q = head().pushOutside(p, 0.003f);
    EXPECT_GE(head().signedDistance(q), 0.003f - 1e-6f);
    if (head().signedDistance(p) >= 0.003f) {
      EXPECT_EQ(q, p) << "a point already outside stays put";
    } else {
      EXPECT_LT(glm::length(q - p), 0.05f);
    }
  }
}
