// HeadDistanceField: the grid covers the head, matches the head's own signed distance near the
// surface, has the right sign, pushes points out to the margin, refuses bad resolutions, and builds
// quickly — for the built-in head and, when ../shared/data has it, the demosthenes OBJ bust.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "Head.h"
#include "HeadDistanceField.h"
#include "HeadFile.h"

using namespace hs::compute;

namespace {

const Head& proceduralHead() {
  static const std::unique_ptr<Head> head = makeProceduralHead();
  return *head;
}

std::filesystem::path demosthenesPath() {
  return std::filesystem::path(HS_SHARED_DATA_DIR) / "demosthenes-low-res.obj";
}

// Null when the third-party file is absent.
const Head* demosthenesHead() {
  static const std::unique_ptr<Head> head =
      std::filesystem::exists(demosthenesPath()) ? loadObjHead(demosthenesPath()) : nullptr;
  return head.get();
}

enum class Which { Procedural, Demosthenes };

class HeadDistanceFieldOnHead : public ::testing::TestWithParam<Which> {
protected:
  void SetUp() override {
    if (GetParam() == Which::Procedural) {
      mHead = &proceduralHead();
    } else {
      mHead = demosthenesHead();
      if (!mHead) GTEST_SKIP() << demosthenesPath() << " is absent (third-party data in ../shared/data)";
    }
  }
  const Head* mHead = nullptr;
};

glm::vec3 gridMin(const HeadDistanceField& f) { return glm::vec3(f.grid().origin); }
glm::vec3 gridMax(const HeadDistanceField& f) {
  const auto& g = f.grid();
  return glm::vec3(g.origin) + glm::vec3(glm::uvec3(g.cellsX, g.cellsY, g.cellsZ)) * glm::vec3(g.cellSize);
}

TEST_P(HeadDistanceFieldOnHead, GridCoversTheHeadWithPadding) {
  const HeadDistanceField field(*mHead, 64);
  const auto& g = field.grid();
  EXPECT_EQ(g.cellSize.x, g.cellSize.y);
  EXPECT_EQ(g.cellSize.x, g.cellSize.z);
  EXPECT_EQ(std::max({g.cellsX, g.cellsY, g.cellsZ}), 64u);
  EXPECT_EQ(field.values().size(), std::size_t{g.cellsX + 1} * (g.cellsY + 1) * (g.cellsZ + 1));

  const Bounds bounds = mHead->mesh().bounds();
  const glm::vec3 extent = bounds.extent();
  const float largest = std::max({extent.x, extent.y, extent.z});
  const glm::vec3 lo = gridMin(field);
  const glm::vec3 hi = gridMax(field);
  for (int a = 0; a < 3; ++a) {
    // At least ~15% of the largest extent on every side (up to a cell of rounding).
    EXPECT_LE(lo[a], bounds.min[a] - 0.15f * largest + 1e-5f) << "axis " << a;
    EXPECT_GE(hi[a], bounds.max[a] + 0.15f * largest - 1e-5f) << "axis " << a;
    EXPECT_LE(hi[a] - lo[a], extent[a] + 0.3f * largest + g.cellSize.x + 1e-5f) << "axis " << a;
  }
  for (const glm::vec3& p : mHead->mesh().positions) {
    ASSERT_TRUE(glm::all(glm::greaterThanEqual(p, lo)) && glm::all(glm::lessThanEqual(p, hi)));
  }
}

TEST_P(HeadDistanceFieldOnHead, MatchesTheHeadNearTheSurfaceWithTheRightSign) {
  const HeadDistanceField field(*mHead, 64);
  const float cell = field.grid().cellSize.x;
  const float halfDiagonal = 0.5f * std::sqrt(3.0f) * cell;
  const Mesh& mesh = mHead->mesh();
  std::mt19937 random(42u);
  std::uniform_int_distribution<std::size_t> vertex(0, mesh.positions.size() - 1);
  std::uniform_real_distribution<float> offset(-2.0f * cell, 2.0f * cell);
  int insideChecked = 0;
  int outsideChecked = 0;
  for (int n = 0; n < 4000; ++n) {
    const std::size_t v = vertex(random);
    const glm::vec3 p = mesh.positions[v] + offset(random) * mesh.normals[v];
    const float exact = mHead->signedDistance(p);
    const float sampled = field.distance(p);
    ASSERT_LE(std::abs(sampled - exact), halfDiagonal)
        << "at (" << p.x << ", " << p.y << ", " << p.z << "): field " << sampled << ", head " << exact;
    if (exact < -halfDiagonal) {
      ASSERT_LT(sampled, 0.0f);
      ++insideChecked;
    }
    if (exact > halfDiagonal) {
      ASSERT_GT(sampled, 0.0f);
      ++outsideChecked;
    }
  }
  EXPECT_GT(insideChecked, 200);
  EXPECT_GT(outsideChecked, 200);

  // Deep inside and far outside.
  const glm::vec3 center = mHead->skull().center;
  EXPECT_LT(field.distance(center), 0.0f);
  EXPECT_GT(field.distance(gridMax(field) - glm::vec3(0.5f * cell)), 0.0f);
}

TEST_P(HeadDistanceFieldOnHead, OutsideTheGridTheDistanceGrowsWithTheDistanceToTheBox) {
  const HeadDistanceField field(*mHead, 32);
  const glm::vec3 hi = gridMax(field);
  const glm::vec3 onBox = 0.5f * (gridMin(field) + hi) * glm::vec3(1, 1, 0) + glm::vec3(0, 0, hi.z);
  const float atBox = field.distance(onBox);
  for (float away : {0.01f, 0.1f, 1.0f, 10.0f}) {
    const float scale = mHead->skull().radius;
    EXPECT_FLOAT_EQ(field.distance(onBox + glm::vec3(0, 0, away * scale)), atBox + away * scale);
  }
  EXPECT_GT(field.distance(hi + glm::vec3(1.0f)), std::sqrt(3.0f));
}

TEST_P(HeadDistanceFieldOnHead, GradientPointsOutward) {
  const HeadDistanceField field(*mHead, 64);
  const Mesh& mesh = mHead->mesh();
  int agree = 0;
  int total = 0;
  for (std::size_t v = 0; v < mesh.positions.size(); v += 7) {
    const glm::vec3 g = field.gradient(mesh.positions[v]);
    EXPECT_NEAR(glm::length(g), 1.0f, 1e-5f);
    agree += glm::dot(g, mHead->gradient(mesh.positions[v])) > 0.8f ? 1 : 0;
    ++total;
  }
  EXPECT_GT(agree, total * 9 / 10) << agree << " of " << total;
}

TEST_P(HeadDistanceFieldOnHead, PushOutsideLandsAtTheMargin) {
  const HeadDistanceField field(*mHead, 64);
  const float margin = 0.02f * mHead->skull().radius;
  const Bounds bounds = mHead->mesh().bounds();
  std::mt19937 random(7u);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  int inside = 0;
  for (int n = 0; n < 5000; ++n) {
    const glm::vec3 p = bounds.min + glm::vec3(unit(random), unit(random), unit(random)) * bounds.extent();
    const float before = field.distance(p);
    if (before < margin) ++inside;
    const glm::vec3 q = field.pushOutside(p, margin);
    if (before >= margin) {
      ASSERT_EQ(q, p) << "a point already outside moved";
      continue;
    }
    const float after = field.distance(q);
    ASSERT_GE(after, 0.99f * margin) << "from (" << p.x << ", " << p.y << ", " << p.z << ") at " << before
                                     << ": ended at " << after;
  }
  EXPECT_GT(inside, 500);
}

// Points just under the head's surface (its mesh vertices moved in along their normals) go out by
// the nearest way: none is thrown across a thin part of the head and on through the face.
TEST_P(HeadDistanceFieldOnHead, PushOutsideGoesOutByTheNearestWay) {
  const HeadDistanceField field(*mHead, 64);
  const float margin = 0.003f;
  const Mesh& mesh = mHead->mesh();
  for (const float depth : {0.005f, 0.01f}) {
    std::size_t far = 0, points = 0;
    float worst = 0.0f;
    for (std::size_t v = 0; v < mesh.positions.size(); v += 3, ++points) {
      const glm::vec3 p = mesh.positions[v] - depth * mesh.normals[v];
      const glm::vec3 q = field.pushOutside(p, margin);
      ASSERT_GE(field.distance(q), 0.99f * margin) << "from (" << p.x << ", " << p.y << ", " << p.z << ")";
      const float travel = glm::distance(p, q) / (margin - field.distance(p));
      worst = std::max(worst, travel);
      far += travel > 3.0f ? 1u : 0u;
    }
    std::printf("[ measured ] %s, %.0f mm deep: %zu of %zu points travel more than 3 times their depth below the "
                "margin, at most %.1f times\n",
                mHead->description().c_str(), 1e3 * depth, far, points, static_cast<double>(worst));
    EXPECT_LT(far * 100, points) << "at " << depth << " m";
  }
}

TEST_P(HeadDistanceFieldOnHead, BuildsAtResolution64WellUnderASecond) {
  const auto start = std::chrono::steady_clock::now();
  const HeadDistanceField field(*mHead, 64);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto& g = field.grid();
  std::printf("%s: head distance field %ux%ux%u cells (%zu values) built in %.1f ms\n",
              mHead->description().c_str(), g.cellsX, g.cellsY, g.cellsZ, field.values().size(), 1e3 * seconds);
#ifdef NDEBUG
  EXPECT_LT(seconds, 1.0);
#endif
}

INSTANTIATE_TEST_SUITE_P(HeadDistanceField, HeadDistanceFieldOnHead, ::testing::Values(Which::Procedural, Which::Demosthenes),
                         [](const ::testing::TestParamInfo<Which>& param) {
                           return std::string(param.param == Which::Procedural ? "BuiltIn" : "Demosthenes");
                         });

TEST(HeadDistanceField, BadResolutionThrowsNamingIt) {
  for (int bad : {-3, 0, 7, 257, 100000}) {
    try {
      const HeadDistanceField field(proceduralHead(), bad);
      ADD_FAILURE() << "no error for resolution " << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("resolution " + std::to_string(bad)), std::string::npos) << e.what();
    }
  }
  EXPECT_NO_THROW(HeadDistanceField(proceduralHead(), 8));
  EXPECT_NO_THROW(HeadDistanceField(proceduralHead(), 256));
}

} // namespace
