// The scalp patch: the surface definition the GPU shares (interpolation at nodes, clamping,
// derivatives), its inverses (closest uv, ray cast), and the fit over the built-in head (and the
// demosthenes bust when ../shared/data is there).
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "Head.h"
#include "HeadFile.h"
#include "ScalpPatch.h"

using namespace hs::compute;

namespace {

// A wavy, non-planar patch with distinct points everywhere.
std::array<glm::vec3, 36> wavyPoints() {
  std::array<glm::vec3, 36> p{};
  for (int iv = 0; iv < 6; ++iv) {
    for (int iu = 0; iu < 6; ++iu) {
      const float u = static_cast<float>(iu);
      const float v = static_cast<float>(iv);
      p[static_cast<std::size_t>(iv * 6 + iu)] = {u + 0.1f * v * v, v, 0.3f * std::sin(u) + 0.2f * std::cos(1.3f * v)};
    }
  }
  return p;
}

const Head& builtInHead() {
  static const std::unique_ptr<Head> h = makeProceduralHead();
  return *h;
}

const ScalpPatch& builtInPatch() {
  static const ScalpPatch patch = ScalpPatch::fit(builtInHead());
  return patch;
}

glm::vec2 gridUV(int i, int j, int n) {
  return {static_cast<float>(i) / static_cast<float>(n), static_cast<float>(j) / static_cast<float>(n)};
}

} // namespace

TEST(ScalpPatch, InterpolatesControlPointsAtNodes) {
  const ScalpPatch patch(wavyPoints());
  for (int iv = 0; iv < 6; ++iv) {
    for (int iu = 0; iu < 6; ++iu) {
      const glm::vec3 expected = wavyPoints()[static_cast<std::size_t>(iv * 6 + iu)];
      const glm::vec3 got = patch.position(gridUV(iu, iv, 5));
      EXPECT_LT(glm::length(got - expected), 1e-5f) << "node " << iu << "," << iv;
    }
  }
}

TEST(ScalpPatch, PhantomEndsAndClamping) {
  // A straight row of equally spaced points: with P[-1] = 2P[0] - P[1] the curve is the line
  // itself, traversed at constant speed.
  std::array<glm::vec3, 36> p{};
  for (int iv = 0; iv < 6; ++iv) {
    for (int iu = 0; iu < 6; ++iu) {
      p[static_cast<std::size_t>(iv * 6 + iu)] = {static_cast<float>(iu), static_cast<float>(iv), 0.0f};
    }
  }
  const ScalpPatch patch(p);
  for (const float u : {0.0f, 0.05f, 0.33f, 0.97f, 1.0f}) {
    const glm::vec3 q = patch.position({u, 0.61f});
    EXPECT_NEAR(q.x, 5.0f * u, 1e-5f);
    EXPECT_NEAR(q.y, 5.0f * 0.61f, 1e-5f);
    EXPECT_NEAR(patch.derivativeU({u, 0.61f}).x, 5.0f, 1e-4f);
  }
  const ScalpPatch wavy(wavyPoints());
  EXPECT_EQ(wavy.position({-0.5f, 2.0f}), wavy.position({0.0f, 1.0f}));
  EXPECT_EQ(wavy.position({1.5f, -1.0f}), wavy.position({1.0f, 0.0f}));
}

TEST(ScalpPatch, DerivativesMatchFiniteDifferences) {
  const ScalpPatch patch(wavyPoints());
  const float h = 1e-3f;
  for (int j = 1; j < 12; ++j) {
    for (int i = 1; i < 12; ++i) {
      const glm::vec2 uv = gridUV(i, j, 12) + glm::vec2(0.013f, -0.007f);
      const glm::vec3 du = (patch.position(uv + glm::vec2(h, 0)) - patch.position(uv - glm::vec2(h, 0))) / (2 * h);
      const glm::vec3 dv = (patch.position(uv + glm::vec2(0, h)) - patch.position(uv - glm::vec2(0, h))) / (2 * h);
      EXPECT_LT(glm::length(patch.derivativeU(uv) - du), 2e-2f) << uv.x << "," << uv.y;
      EXPECT_LT(glm::length(patch.derivativeV(uv) - dv), 2e-2f) << uv.x << "," << uv.y;
      const glm::vec3 n = patch.normal(uv);
      EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
      EXPECT_NEAR(glm::dot(n, du), 0.0f, 2e-2f * glm::length(du));
    }
  }
}

TEST(ScalpPatch, ToGpuCopiesControlPoints) {
  const ScalpPatch patch(wavyPoints());
  const auto gpu = patch.toGpu();
  for (std::size_t i = 0; i < 36; ++i) {
    EXPECT_EQ(glm::vec3(gpu.controlPoints[i]), wavyPoints()[i]);
    EXPECT_EQ(gpu.controlPoints[i].w, 1.0f);
  }
}

TEST(ScalpPatch, ClosestUVInvertsPosition) {
  const ScalpPatch& patch = builtInPatch();
  for (int j = 0; j <= 20; ++j) {
    for (int i = 0; i <= 20; ++i) {
      const glm::vec2 uv = gridUV(i, j, 20);
      const glm::vec2 back = patch.closestUV(patch.position(uv));
      EXPECT_LT(glm::length(back - uv), 1e-4f) << "uv " << uv.x << "," << uv.y << " came back " << back.x << ","
                                               << back.y;
    }
  }
  // A point above the patch maps to the uv below it.
  const glm::vec2 uv(0.37f, 0.58f);
  const glm::vec3 above = patch.position(uv) + 0.01f * patch.normal(uv);
  EXPECT_LT(glm::length(patch.closestUV(above) - uv), 1e-3f);
}

TEST(ScalpPatch, RaycastHitsAndMisses) {
  const ScalpPatch& patch = builtInPatch();
  const glm::vec3 center = builtInHead().skull().center;
  for (const glm::vec3 from : {glm::vec3(0.0f, 0.5f, 0.0f), glm::vec3(0.1f, 0.4f, 0.2f), glm::vec3(-0.3f, 0.2f, -0.3f)}) {
    const glm::vec3 origin = center + from;
    const glm::vec3 dir = glm::normalize(-from);
    const auto hit = patch.raycast(origin, -from); // not unit: the cast normalises
    ASSERT_TRUE(hit) << "ray from " << from.x << "," << from.y << "," << from.z;
    EXPECT_LT(glm::length(hit->position - patch.position(hit->uv)), 1e-6f);
    EXPECT_LT(glm::length(origin + hit->t * dir - hit->position), 1e-4f) << "hit lies on the ray";
    EXPECT_GT(hit->t, 0.0f);
    EXPECT_LT(hit->t, glm::length(from));
  }
  // From above the crown the hit is near the middle of the patch.
  const auto top = patch.raycast(center + glm::vec3(0.0f, 0.5f, 0.0f), {0.0f, -1.0f, 0.0f});
  ASSERT_TRUE(top);
  EXPECT_NEAR(top->uv.x, 0.5f, 0.05f);
  EXPECT_NEAR(top->uv.y, 0.5f, 0.25f);
  EXPECT_FALSE(patch.raycast(center + glm::vec3(0.0f, 0.5f, 0.0f), {0.0f, 1.0f, 0.0f})) << "pointing away";
  EXPECT_FALSE(patch.raycast(center + glm::vec3(0.5f, 0.5f, 0.0f), {0.0f, 0.0f, 1.0f})) << "passing beside";
  EXPECT_FALSE(patch.raycast(center, {0.0f, 0.0f, 0.0f})) << "zero direction";
}

TEST(ScalpPatch, FitOrientationAndNormalsPointOutOfTheHead) {
  const ScalpPatch& patch = builtInPatch();
  const glm::vec3 center = builtInHead().skull().center;
  for (int j = 0; j <= 40; ++j) {
    for (int i = 0; i <= 40; ++i) {
      const glm::vec2 uv = gridUV(i, j, 40);
      const glm::vec3 n = glm::cross(patch.derivativeU(uv), patch.derivativeV(uv));
      ASSERT_GT(glm::dot(n, patch.position(uv) - center), 0.0f) << "uv " << uv.x << "," << uv.y;
      ASSERT_GT(glm::dot(patch.normal(uv), builtInHead().gradient(patch.position(uv))), 0.5f)
          << "uv " << uv.x << "," << uv.y;
    }
  }
  // u runs from the left ear (-x) to the right ear (+x); v from the forehead (+z) to the nape.
  EXPECT_LT(patch.position({0.0f, 0.5f}).x, center.x - 0.06f);
  EXPECT_GT(patch.position({1.0f, 0.5f}).x, center.x + 0.06f);
  EXPECT_GT(patch.position({0.5f, 0.0f}).z, center.z + 0.08f);
  EXPECT_LT(patch.position({0.5f, 1.0f}).z, center.z - 0.08f);
  EXPECT_GT(patch.derivativeU({0.5f, 0.5f}).x, 0.0f);
  EXPECT_LT(patch.derivativeV({0.5f, 0.5f}).z, 0.0f);
}

// Tolerance: the patch stays outside the built-in head (signed distance >= -0.5 mm) and within
// 8 mm of it over a dense grid (measured: about +0.3 mm to +6 mm, the largest over the temples and
// where the cranium meets the neck, which six control points a side cannot follow closely).
TEST(ScalpPatch, FitStaysWithinMinusHalfToPlus8MillimetresOfBuiltInHead) {
  const ScalpPatch& patch = builtInPatch();
  float lo = 1e9f;
  float hi = -1e9f;
  for (int j = 0; j <= 100; ++j) {
    for (int i = 0; i <= 100; ++i) {
      const float d = builtInHead().signedDistance(patch.position(gridUV(i, j, 100)));
      lo = std::min(lo, d);
      hi = std::max(hi, d);
    }
  }
  std::printf("built-in head: patch signed distance %.2f mm .. %.2f mm\n", lo * 1000.0f, hi * 1000.0f);
  EXPECT_GE(lo, -0.0005f);
  EXPECT_LE(hi, 0.008f);
}

TEST(ScalpPatch, FitCoversScalpButNotFace) {
  const ScalpPatch& patch = builtInPatch();
  const auto distanceToPatch = [&](glm::vec3 p) { return glm::length(patch.position(patch.closestUV(p)) - p); };
  // Crown, back of the skull, both sides above the ears, the upper forehead: on the patch.
  for (const glm::vec3 p : {glm::vec3(0.0f, 0.137f, -0.01f), glm::vec3(0.0f, 0.03f, -0.115f), glm::vec3(0.07f, 0.06f, -0.01f),
                            glm::vec3(-0.07f, 0.06f, -0.01f), glm::vec3(0.0f, 0.10f, 0.06f)}) {
    EXPECT_LT(distanceToPatch(builtInHead().pushOutside(p, 0.0f)), 0.008f) << p.x << "," << p.y << "," << p.z;
  }
  // Eyes, nose, mouth and chin, and the ears themselves: well away from it.
  for (const glm::vec3 p : {glm::vec3(0.031f, 0.011f, 0.078f), glm::vec3(0.0f, -0.021f, 0.11f), glm::vec3(0.0f, -0.055f, 0.09f),
                            glm::vec3(0.0f, -0.1f, 0.07f), glm::vec3(0.085f, 0.0f, -0.014f)}) {
    EXPECT_GT(distanceToPatch(p), 0.02f) << p.x << "," << p.y << "," << p.z;
  }
}

TEST(ScalpPatch, FitOverDemosthenes) {
  const std::filesystem::path path = std::filesystem::path(HS_SHARED_DATA_DIR) / "demosthenes-low-res.obj";
  if (!std::filesystem::exists(path)) {
    GTEST_SKIP() << path << " is absent (third-party data in ../shared/data)";
  }
  const auto head = loadObjHead(path);
  const ScalpPatch patch = ScalpPatch::fit(*head);
  const SkullFrame& s = head->skull();
  float lo = 1e9f;
  float hi = -1e9f;
  for (int j = 0; j <= 60; ++j) {
    for (int i = 0; i <= 60; ++i) {
      const glm::vec2 uv = gridUV(i, j, 60);
      const glm::vec3 p = patch.position(uv);
      const float d = head->signedDistance(p);
      lo = std::min(lo, d);
      hi = std::max(hi, d);
      ASSERT_GT(glm::dot(patch.normal(uv), p - s.center), 0.0f) << "uv " << uv.x << "," << uv.y;
    }
  }
  std::printf("demosthenes: patch signed distance %.4f .. %.4f (skull radius %.3f)\n", lo, hi, s.radius);
  // The bust has sculpted curls a few percent of the skull radius high, which a 6x6 patch bridges.
  EXPECT_GT(lo, -0.05f * s.radius);
  EXPECT_LT(hi, 0.2f * s.radius);
}
