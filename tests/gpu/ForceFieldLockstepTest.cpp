// Lockstep test of the GSFS field: ForceFieldPass (the host splat, sparseForceField, and
// force_field.comp) runs alone on the GPU over seeded strokes on a grid whose cell count is not a
// multiple of the workgroup size, and every cell is compared with reference/ForceFieldReference
// at the same time and falloff.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "Buffer.h"
#include "ForceField.h"
#include "ForceFieldPass.h"
#include "FormationFixtures.h"
#include "GpuTest.h"
#include "ForceFieldReference.h"

namespace hs::test {
namespace {

namespace reference = compute::reference;

// 7 x 5 x 3 = 105 cells: one full workgroup and a partial one, so the bounds guard runs.
gpu::GridGpu oddGrid() {
  gpu::GridGpu g{};
  g.origin = glm::vec4(-0.2f, -0.1f, -0.1f, 1.0f);
  g.cellSize = glm::vec4(0.05f, 0.05f, 0.05f, 0.0f);
  g.cellsX = 7;
  g.cellsY = 5;
  g.cellsZ = 3;
  return g;
}

// Four wandering strokes through (and partly out of) the grid: a gust from t = 1 for 2 s, a short
// gust from t = 0.5 for 1 s, a steady wind from t = 0, a steady wind that starts at t = 5.
std::vector<gpu::ForceSegmentGpu> seededSegments(const gpu::GridGpu& grid, std::uint32_t seed) {
  SeededRandom random{seed};
  const glm::vec3 lo(grid.origin);
  const glm::vec3 extent = glm::vec3(grid.cellsX, grid.cellsY, grid.cellsZ) * glm::vec3(grid.cellSize);
  struct Timing {
    float strength, startTime, duration;
  };
  const Timing timings[] = {{40.0f, 1.0f, 2.0f}, {-25.0f, 0.5f, 1.0f}, {12.0f, 0.0f, 0.0f}, {30.0f, 5.0f, -1.0f}};
  std::vector<gpu::ForceSegmentGpu> all;
  for (const Timing& timing : timings) {
    std::vector<glm::vec3> points;
    glm::vec3 p = lo + glm::vec3(-0.1f, random.next(), random.next()) * extent;
    for (int i = 0; i < 12; ++i) {
      points.push_back(p);
      p += glm::vec3(0.12f + 0.05f * random.next(), random.next() - 0.5f, 0.6f * (random.next() - 0.5f)) *
           (0.3f * extent);
    }
    const auto segments = compute::splitAtCellWalls(points, grid, timing.strength, timing.startTime, timing.duration);
    all.insert(all.end(), segments.begin(), segments.end());
  }
  return all;
}

std::vector<glm::vec4> runPass(engine::Context& context, const gpu::GridGpu& grid,
                               const std::vector<gpu::ForceSegmentGpu>& segments, std::uint32_t falloff,
                               float time) {
  const compute::ForceFieldPass pass(context, grid, segments, falloff);
  context.submitAndWait([&](VkCommandBuffer cmd) { pass.record(cmd, time); });
  return engine::readBufferAs<glm::vec4>(context, pass.buffers().forces);
}

struct FieldCase {
  const char* name;
  std::uint32_t falloffCells;
  float time;
  bool expectForce;
};

void PrintTo(const FieldCase& c, std::ostream* os) { *os << c.name; }

class ForceFieldLockstep : public GpuTest, public ::testing::WithParamInterface<FieldCase> {};

TEST_P(ForceFieldLockstep, EveryCellMatchesTheReference) {
  const FieldCase& c = GetParam();
  const gpu::GridGpu grid = oddGrid();
  const auto segments = seededSegments(grid, 20240611u);
  ASSERT_GT(segments.size(), 20u);

  const auto gpuForces = runPass(context(), grid, segments, c.falloffCells, c.time);
  const auto cpuForces = reference::forceField(grid, segments, c.time, c.falloffCells);
  ASSERT_EQ(gpuForces.size(), 105u);
  ASSERT_EQ(cpuForces.size(), 105u);
  EXPECT_TRUE(closeElements(gpuForces, cpuForces, "cell", 1e-4f, 1e-5f));

  std::size_t pushed = 0;
  for (const glm::vec4& f : cpuForces) pushed += glm::length(glm::vec3(f)) > 0.0f ? 1 : 0;
  if (c.expectForce) {
    EXPECT_GT(pushed, 3u) << "the case must exercise the field";
  } else {
    EXPECT_EQ(pushed, 0u);
  }
}

INSTANTIATE_TEST_SUITE_P(
    ForceFieldSeededStrokes, ForceFieldLockstep,
    ::testing::Values(FieldCase{"gustHalfFaded", 0, 2.0f, true},    // first gust at 1/2, short gust gone
                      FieldCase{"shortGustFading", 0, 0.75f, true},  // short gust at 3/4, first not started
                      FieldCase{"beforeEveryStart", 0, -1.0f, false},
                      FieldCase{"steadyOnly", 0, 100.0f, true},      // gusts gone, both winds blowing
                      FieldCase{"falloffOne", 1, 2.0f, true},
                      FieldCase{"falloffThree", 3, 1.5f, true}),
    [](const ::testing::TestParamInfo<FieldCase>& param) { return std::string(param.param.name); });

class ForceFieldPassTest : public GpuTest {};

TEST_F(ForceFieldPassTest, NoStrokesGiveAStillField) {
  const gpu::GridGpu grid = oddGrid();
  const auto forces = runPass(context(), grid, {}, 2, 1.0f);
  ASSERT_EQ(forces.size(), 105u);
  for (std::size_t i = 0; i < forces.size(); ++i) EXPECT_EQ(forces[i], glm::vec4(0.0f)) << "cell " << i;
}

TEST_F(ForceFieldPassTest, ReRecordingAtAnotherTimeRewritesTheField) {
  const gpu::GridGpu grid = oddGrid();
  const auto segments = seededSegments(grid, 7u);
  const compute::ForceFieldPass pass(context(), grid, segments, 0);
  for (const float time : {2.0f, -1.0f, 100.0f}) {
    context().submitAndWait([&](VkCommandBuffer cmd) { pass.record(cmd, time); });
    const auto gpuForces = engine::readBufferAs<glm::vec4>(context(), pass.buffers().forces);
    EXPECT_TRUE(closeElements(gpuForces, reference::forceField(grid, segments, time, 0), "cell", 1e-4f, 1e-5f))
        << "time " << time;
  }
}

TEST(ForceGroups, EachRunOfOneTimingIsOneGroup) {
  const auto segment = [](float startTime, float duration) {
    gpu::ForceSegmentGpu s{};
    s.startTime = startTime;
    s.duration = duration;
    return s;
  };
  // Two strokes of the same timing drawn apart stay two groups; a group is a run, not a timing.
  const std::vector<gpu::ForceSegmentGpu> segments = {segment(1, 2), segment(1, 2), segment(0, 0),
                                                      segment(1, 0.5f), segment(1, 2)};
  const std::vector<gpu::ForceGroupGpu> groups = compute::forceGroups(segments);
  ASSERT_EQ(groups.size(), 4u);
  const std::uint32_t first[] = {0, 2, 3, 4}, count[] = {2, 1, 1, 1};
  for (std::size_t g = 0; g < groups.size(); ++g) {
    EXPECT_EQ(groups[g].firstSegment, first[g]) << "group " << g;
    EXPECT_EQ(groups[g].segmentCount, count[g]) << "group " << g;
    EXPECT_EQ(groups[g].startTime, segments[first[g]].startTime) << "group " << g;
    EXPECT_EQ(groups[g].duration, segments[first[g]].duration) << "group " << g;
  }
  EXPECT_TRUE(compute::forceGroups({}).empty());
}

// Each group's entries are that group's field alone at full strength, as the reference computes
// it from the group's segments at its start time (time factor 1), in every cell.
TEST(SparseForceField, EachGroupsEntriesAreItsFieldAtFullStrength) {
  const gpu::GridGpu grid = oddGrid();
  const auto segments = seededSegments(grid, 20240611u);
  for (const std::uint32_t falloff : {0u, 2u}) {
    const compute::SparseForceField field = compute::sparseForceField(grid, segments, falloff);
    ASSERT_EQ(field.groups.size(), 4u);
    ASSERT_EQ(field.cellStarts.size(), 106u);
    EXPECT_EQ(field.cellStarts.front(), 0u);
    EXPECT_EQ(field.cellStarts.back(), field.entries.size());
    std::vector<std::vector<glm::vec4>> fromEntries(4, std::vector<glm::vec4>(105, glm::vec4(0.0f)));
    for (std::size_t c = 0; c < 105; ++c) {
      ASSERT_LE(field.cellStarts[c], field.cellStarts[c + 1]) << "cell " << c;
      for (std::uint32_t e = field.cellStarts[c]; e < field.cellStarts[c + 1]; ++e) {
        const gpu::ForceEntryGpu& entry = field.entries[e];
        ASSERT_LT(entry.group, 4u);
        if (e > field.cellStarts[c]) {
          EXPECT_LT(field.entries[e - 1].group, entry.group) << "cell " << c << " in group order";
        }
        fromEntries[entry.group][c] = glm::vec4(entry.forceX, entry.forceY, entry.forceZ, 0.0f);
      }
    }
    std::size_t reached = 0;
    for (std::size_t g = 0; g < 4; ++g) {
      const gpu::ForceGroupGpu& group = field.groups[g];
      const std::span<const gpu::ForceSegmentGpu> own(segments.data() + group.firstSegment, group.segmentCount);
      const auto expected = reference::forceField(grid, own, group.startTime, falloff);
      EXPECT_TRUE(closeElements(fromEntries[g], expected, "cell", 1e-5f, 1e-6f)) << "group " << g << ", falloff " << falloff;
      for (const glm::vec4& f : expected) reached += f != glm::vec4(0.0f) ? 1 : 0;
    }
    // No entry where no group reaches (cancelling segments aside, which these strokes have none of).
    EXPECT_EQ(field.entries.size(), reached) << "falloff " << falloff;
    EXPECT_LT(field.entries.size(), 4u * 105u) << "the strokes must leave cells unreached";
  }
}

// 500 strokes, each with its own timing, on a 32-cell grid: a dense field per timing would need
// 500 x 32768 x 16 bytes (250 MiB, over lavapipe's 128 MiB binding); the entries fit, and the
// field still matches the reference while some gusts fade and others have not started.
TEST_F(ForceFieldPassTest, FiveHundredStrokeTimingsFitAndMatchTheReference) {
  gpu::GridGpu grid{};
  grid.origin = glm::vec4(-0.16f, -0.16f, -0.16f, 1.0f);
  grid.cellSize = glm::vec4(0.01f, 0.01f, 0.01f, 0.0f);
  grid.cellsX = grid.cellsY = grid.cellsZ = 32;
  SeededRandom random{500u};
  std::vector<gpu::ForceSegmentGpu> segments;
  for (int i = 0; i < 500; ++i) {
    std::vector<glm::vec3> points;
    glm::vec3 p = glm::vec3(grid.origin) + glm::vec3(random.next(), random.next(), random.next()) * 0.32f;
    for (int k = 0; k < 4; ++k, p += (glm::vec3(random.next(), random.next(), random.next()) - 0.5f) * 0.04f)
      points.push_back(p);
    const auto s = compute::splitAtCellWalls(points, grid, 10.0f + static_cast<float>(i % 7), 0.002f * static_cast<float>(i),
                                             i % 5 == 0 ? 0.0f : 0.3f + 0.001f * static_cast<float>(i));
    segments.insert(segments.end(), s.begin(), s.end());
  }
  const compute::ForceFieldPass pass(context(), grid, segments, 2);
  ASSERT_EQ(pass.buffers().groupCount, 500u);
  EXPECT_LT(std::uint64_t{pass.buffers().entryCount} * sizeof(gpu::ForceEntryGpu), (500ull * 32768 * 16) / 20)
      << "the entries hold what the strokes reach, not every cell for every timing";
  const float time = 0.6f;
  context().submitAndWait([&](VkCommandBuffer cmd) { pass.record(cmd, time); });
  const auto gpuForces = engine::readBufferAs<glm::vec4>(context(), pass.buffers().forces);
  EXPECT_TRUE(closeElements(gpuForces, reference::forceField(grid, segments, time, 2), "cell", 1e-3f, 1e-5f));
}

TEST_F(ForceFieldPassTest, FalloffBeyondTheLimitIsRefused) {
  EXPECT_THROW(compute::ForceFieldPass(context(), oddGrid(), {}, compute::kMaxForceFalloffCells + 1),
               std::invalid_argument);
}

} // namespace
} // namespace hs::test
