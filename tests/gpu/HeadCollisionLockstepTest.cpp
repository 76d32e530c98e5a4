// Lockstep test of head_collision.comp: seeded render points, many of them inside the head, pushed
// out once on the GPU and once by reference::headCollision, compared element by element; then the
// pass's promises on the GPU result: every non-root point at least 0.99 margin outside, points
// already outside and every root unchanged bit for bit, widths untouched.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <algorithm>
#include <filesystem>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/glm.hpp>

#include "Buffer.h"
#include "FormationFixtures.h"
#include "GpuTest.h"
#include "Head.h"
#include "HeadCollisionPass.h"
#include "HeadDistanceBuffers.h"
#include "HeadDistanceField.h"
#include "HeadFile.h"
#include "CollisionReference.h"

namespace hs::test {
namespace {

enum class Which { BuiltIn, Demosthenes };

struct Case {
  const char* name;
  Which head;
  std::uint32_t strandCount;
  std::uint32_t seed;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

std::filesystem::path demosthenesPath() {
  return std::filesystem::path(HS_SHARED_DATA_DIR) / "demosthenes-low-res.obj";
}

const compute::Head* headFor(Which which) {
  if (which == Which::BuiltIn) {
    static const std::unique_ptr<compute::Head> head = compute::makeProceduralHead();
    return head.get();
  }
  static const std::unique_ptr<compute::Head> head =
      std::filesystem::exists(demosthenesPath()) ? compute::loadObjHead(demosthenesPath()) : nullptr;
  return head.get();
}

bool sameBits(const glm::vec4& a, const glm::vec4& b) { return std::memcmp(&a, &b, sizeof(a)) == 0; }

struct SeededPoints {
  std::vector<gpu::StrandGpu> strands;
  std::vector<glm::vec4> points;
};

// Strands of 2..39 render points (strand 1 root-only) wandering through the head's mesh
// bounds, so roughly half their points start inside the head; roots too may start inside.
SeededPoints seedPoints(const compute::Head& head, std::uint32_t strandCount, std::uint32_t seed) {
  SeededPoints out;
  SeededRandom random{seed};
  const compute::Bounds bounds = head.mesh().bounds();
  const float step = 0.15f * head.skull().radius;
  for (std::uint32_t s = 0; s < strandCount; ++s) {
    gpu::StrandGpu strand{};
    strand.wisp = 0;
    strand.imitatorIndex = s;
    strand.firstRenderPoint = static_cast<std::uint32_t>(out.points.size());
    strand.renderPointCount = s == 1 ? 1u : 2u + static_cast<std::uint32_t>(38.0f * random.next());
    strand.thicknessScale = 1.0f;
    glm::vec3 p = bounds.min + glm::vec3(random.next(), random.next(), random.next()) * bounds.extent();
    for (std::uint32_t k = 0; k < strand.renderPointCount; ++k) {
      if (k > 0) p += step * (glm::vec3(random.next(), random.next(), random.next()) - 0.5f);
      out.points.emplace_back(p, 1e-4f * (1.0f + random.next()));
    }
    out.strands.push_back(strand);
  }
  return out;
}

// Names the first strand, point and component where |gpu - cpu| > atol + rtol * |cpu|.
::testing::AssertionResult closePoints(const std::vector<gpu::StrandGpu>& strands, const std::vector<glm::vec4>& gpuPoints,
                                       const std::vector<glm::vec4>& cpuPoints, float atol, float rtol) {
  if (gpuPoints.size() < cpuPoints.size())
    return ::testing::AssertionFailure() << "gpu has " << gpuPoints.size() << " points, cpu " << cpuPoints.size();
  for (std::size_t s = 0; s < strands.size(); ++s)
    for (std::uint32_t k = 0; k < strands[s].renderPointCount; ++k) {
      const std::size_t i = std::size_t{strands[s].firstRenderPoint} + k;
      for (int c = 0; c < 4; ++c) {
        const float g = gpuPoints[i][c];
        const float r = cpuPoints[i][c];
        if (!(std::abs(g - r) <= atol + rtol * std::abs(r))) {
          return ::testing::AssertionFailure() << "strand " << s << ", point " << k << " (render point " << i
                                               << "), component " << c << ": gpu " << g << ", cpu " << r
                                               << " (|diff| " << std::abs(g - r) << ")";
        }
      }
    }
  return ::testing::AssertionSuccess();
}

class HeadCollisionLockstep : public GpuTest, public ::testing::WithParamInterface<Case> {};

TEST_P(HeadCollisionLockstep, MatchesTheReferenceAndLeavesEveryPointOutside) {
  const Case& c = GetParam();
  const compute::Head* head = headFor(c.head);
  if (!head) GTEST_SKIP() << demosthenesPath() << " is absent (third-party data in ../shared/data)";
  const compute::HeadDistanceField field(*head, 64);
  const float margin = 0.02f * head->skull().radius;
  const SeededPoints seeded = seedPoints(*head, c.strandCount, c.seed);

  const compute::HeadDistanceBuffers sdf(context(), field);
  const engine::Buffer strands = engine::createDeviceBuffer(
      context(), std::span<const gpu::StrandGpu>(seeded.strands), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "strands");
  engine::Buffer points = engine::createDeviceBuffer(context(), std::span<const glm::vec4>(seeded.points),
                                                     VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "render points");
  const compute::HeadCollisionPass pass(context(), strands, points, c.strandCount, sdf, margin);
  // Both methods give the same points: the slope bound only skips samples of points it proves
  // outside.
  compute::HeadCollisionPass::setMethod(compute::CollisionMethod::Bound);
  context().submitAndWait([&](VkCommandBuffer cmd) { pass.record(cmd); });
  const auto boundPoints = engine::readBufferAs<glm::vec4>(context(), points);
  engine::uploadBuffer(context(), points, seeded.points.data(), seeded.points.size() * sizeof(glm::vec4));
  compute::HeadCollisionPass::setMethod(compute::CollisionMethod::Sample); // the default, left set
  context().submitAndWait([&](VkCommandBuffer cmd) { pass.record(cmd); });
  const auto gpuPoints = engine::readBufferAs<glm::vec4>(context(), points);
  ASSERT_EQ(boundPoints.size(), gpuPoints.size());
  for (std::size_t i = 0; i < gpuPoints.size(); ++i)
    ASSERT_TRUE(sameBits(boundPoints[i], gpuPoints[i])) << "render point " << i << " differs between the methods";

  std::vector<glm::vec4> cpuPoints = seeded.points;
  compute::reference::headCollision(seeded.strands, cpuPoints, field, margin);

  std::size_t startedInside = 0;
  for (const gpu::StrandGpu& s : seeded.strands)
    for (std::uint32_t k = 1; k < s.renderPointCount; ++k)
      startedInside += field.distance(glm::vec3(seeded.points[s.firstRenderPoint + k])) < margin ? 1u : 0u;
  EXPECT_GT(startedInside, seeded.points.size() / 4) << "the case must put many points inside the head";
  float largestDiff = 0.0f;
  for (std::size_t i = 0; i < cpuPoints.size(); ++i)
    largestDiff = std::max(largestDiff, glm::length(glm::vec3(gpuPoints[i]) - glm::vec3(cpuPoints[i])));
  std::printf("%s: %zu of %zu render points started inside the margin; largest |gpu - cpu| %.3g skull radii\n",
              head->description().c_str(), startedInside, cpuPoints.size(), largestDiff / head->skull().radius);

  // Scene-unit tolerance scaled by the head: the reference sums the corners with their weights where
  // the kernel nests interpolations, and a Newton step divides the shortfall by a slope as small as
  // 1/4 over several steps, so rounding differs by up to 1e-4 skull radii (measured 9.2e-5); the
  // tolerance, 3e-4, is 1/240 of a cell, and a wrong axis or corner moves a point by a good part of
  // a cell.
  EXPECT_TRUE(closePoints(seeded.strands, gpuPoints, cpuPoints, 3e-4f * head->skull().radius, 1e-5f));

  for (std::size_t s = 0; s < seeded.strands.size(); ++s) {
    const gpu::StrandGpu& strand = seeded.strands[s];
    for (std::uint32_t k = 0; k < strand.renderPointCount; ++k) {
      const std::size_t i = std::size_t{strand.firstRenderPoint} + k;
      const glm::vec4& before = seeded.points[i];
      const glm::vec4& after = gpuPoints[i];
      const std::string where = "strand " + std::to_string(s) + ", point " + std::to_string(k);
      ASSERT_EQ(std::memcmp(&before.w, &after.w, sizeof(float)), 0) << where << ": width changed";
      if (k == 0) {
        ASSERT_TRUE(sameBits(before, after)) << where << ": the root moved";
        continue;
      }
      if (field.distance(glm::vec3(before)) >= margin) {
        ASSERT_TRUE(sameBits(before, after)) << where << ": a point already outside moved";
      }
      const float d = field.distance(glm::vec3(after));
      ASSERT_GE(d, 0.99f * margin) << where << " ends " << d << " from the head (margin " << margin << ")";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    HeadCollision, HeadCollisionLockstep,
    ::testing::Values(Case{"single", Which::BuiltIn, 1u, 3u},
                      // 1001 strands: not a multiple of the workgroup size, so the bounds guard runs.
                      Case{"odd", Which::BuiltIn, 1001u, 17u},
                      Case{"demosthenes", Which::Demosthenes, 333u, 29u}),
    [](const ::testing::TestParamInfo<Case>& param) { return std::string(param.param.name); });

class HeadCollisionPassTest : public GpuTest {};

TEST_F(HeadCollisionPassTest, RejectsABadMargin) {
  const compute::HeadDistanceField field(*headFor(Which::BuiltIn), 8);
  const compute::HeadDistanceBuffers sdf(context(), field);
  const gpu::StrandGpu strand{};
  const glm::vec4 point(0.0f);
  const engine::Buffer strands =
      engine::createDeviceBuffer(context(), &strand, sizeof(strand), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "strands");
  const engine::Buffer points =
      engine::createDeviceBuffer(context(), &point, sizeof(point), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "points");
  for (float bad : {-1e-3f, std::nanf(""), INFINITY}) {
    EXPECT_THROW(compute::HeadCollisionPass(context(), strands, points, 1u, sdf, bad), std::invalid_argument) << bad;
  }
}

} // namespace
} // namespace hs::test
