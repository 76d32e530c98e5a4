// Lockstep tests of explicit (imported) strands: spiral roots, imitator offsets and fuzziness run
// alone on the GPU over a layout that mixes formed and explicit wisps, and the fused strand
// formation over the same layout, compared element by element with the CPU reference; at rest the
// explicit strands come back as given, and when the skeleton moves they follow it.
#include <gtest/gtest.h>

#include "Buffer.h"
#include "FormationFixtures.h"
#include "GpuTest.h"
#include "HairBuffers.h"
#include "FormationReference.h"
#include "CollisionReference.h"

namespace hs::test {
namespace {

using compute::HairBuffers;
namespace reference = compute::reference;

// A formed wisp first (with fuzziness, so the explicit ones must be left alone), then explicit
// wisps of 1, 61 and 4 strands whose imitators have 2 to 64 points: 71 strands in all, more than
// one workgroup and not a multiple of it.
struct MixedHair {
  std::vector<compute::CapturedWisp> wisps;
  std::vector<std::vector<std::vector<glm::vec3>>> imitators;
  compute::HairLayout layout;
};

MixedHair makeMixedHair(const compute::ScalpPatch& patch) {
  MixedHair hair;
  TestHair formed = makeTestHair(patch, {5}, {7}, 11);
  hair.wisps.push_back(formed.wisps[0]);
  const std::vector<std::uint32_t> explicitStrands = {1, 61, 4};
  const std::vector<std::uint32_t> skeletonPoints = {9, 12, 2};
  SeededRandom random{5};
  for (std::size_t w = 0; w < explicitStrands.size(); ++w) {
    compute::CapturedWisp wisp;
    wisp.rootUV = {0.2f + 0.25f * static_cast<float>(w), 0.4f + 0.1f * static_cast<float>(w)};
    const glm::vec3 root = patch.position(wisp.rootUV);
    const glm::vec3 normal = patch.normal(wisp.rootUV);
    glm::vec3 p = root;
    for (std::uint32_t j = 0; j < skeletonPoints[w]; ++j) {
      if (j > 0) p += 0.015f * glm::normalize(0.5f * normal + glm::vec3(0.3f * std::sin(static_cast<float>(j)), -1.0f, 0.1f));
      wisp.points.push_back({p, 0.0f, 0.0f});
    }
    std::vector<std::vector<glm::vec3>> imitators;
    for (std::uint32_t k = 1; k < explicitStrands[w]; ++k) {
      const std::uint32_t n = 2 + (k * 7 + static_cast<std::uint32_t>(w)) % 63; // 2 .. 64 points
      const glm::vec3 shift(0.01f * (random.next() - 0.5f), 0.004f * random.next(), 0.01f * (random.next() - 0.5f));
      std::vector<glm::vec3> strand;
      glm::vec3 q = root + shift;
      for (std::uint32_t j = 0; j < n; ++j) {
        if (j > 0) q += (0.2f / static_cast<float>(n)) * glm::normalize(glm::vec3(random.next() - 0.5f, -1.0f, 0.3f));
        strand.push_back(q);
      }
      imitators.push_back(std::move(strand));
    }
    hair.wisps.push_back(std::move(wisp));
    hair.imitators.push_back(std::move(imitators));
  }
  std::vector<compute::WispInput> inputs;
  inputs.push_back({&hair.wisps[0], formed.inputs[0].style});
  for (std::size_t w = 0; w < explicitStrands.size(); ++w) {
    compute::WispInput input{&hair.wisps[w + 1], compute::WispStyle{}};
    input.style.strandCount = explicitStrands[w];
    input.style.seed = 40 + static_cast<std::uint32_t>(w);
    input.explicitStrands = true;
    input.imitators = hair.imitators[w];
    input.rootNormal = patch.normal(hair.wisps[w + 1].rootUV);
    inputs.push_back(input);
  }
  hair.layout = compute::buildHairLayout(inputs, compute::FormationSettings{});
  return hair;
}

// The points a strand was given: the skeleton's control points or its imitator's points.
std::vector<glm::vec3> givenPoints(const MixedHair& hair, const gpu::StrandGpu& s) {
  const compute::CapturedWisp& wisp = hair.wisps[s.wisp];
  if (s.imitatorIndex == 0) {
    std::vector<glm::vec3> points;
    for (const compute::CapturedPoint& p : wisp.points) points.push_back(p.position);
    return points;
  }
  return hair.imitators[s.wisp - 1][s.imitatorIndex - 1];
}

class ExplicitStrandsLockstep : public GpuTest {};

TEST_F(ExplicitStrandsLockstep, PassesMatchTheReferenceAndKeepTheGivenShapeAtRest) {
  const compute::ScalpPatch patch = capPatch();
  MixedHair hair = makeMixedHair(patch);
  const compute::HairLayout& layout = hair.layout;
  ASSERT_EQ(layout.strandCount(), 71u);
  ASSERT_EQ(layout.explicitOffsets.size(), layout.strandPointCount);
  HairBuffers buffers(context(), layout, patch);

  const auto roots = reference::spiralRoots(layout, patch);
  EXPECT_TRUE(kernelMatches(context(), buffers, compute::Pass::SpiralRoots, buffers.roots, roots, "strand root", 2e-6f));

  upload(context(), buffers.roots, roots);
  const auto frames = reference::skeletonFrames(layout, roots);
  runAlone(context(), buffers, compute::Pass::SkeletonFrames);
  upload(context(), buffers.frames, frames);
  const auto points = reference::imitatorOffsets(layout, roots, frames);
  runAlone(context(), buffers, compute::Pass::ImitatorOffsets);
  const auto gpuPoints = engine::readBufferAs<glm::vec4>(context(), buffers.strandPoints);
  EXPECT_TRUE(closeElements(gpuPoints, points, "strand point", 2e-6f));

  // At rest every explicit strand is where it was given.
  float worst = 0.0f;
  for (const gpu::StrandGpu& s : layout.strands) {
    if (!(s.flags & gpu::kStrandExplicit)) continue;
    const std::vector<glm::vec3> given = givenPoints(hair, s);
    ASSERT_EQ(given.size(), s.pointCount);
    for (std::uint32_t j = 0; j < s.pointCount; ++j)
      worst = std::max(worst, glm::length(glm::vec3(gpuPoints[s.firstPoint + j]) - given[j]));
  }
  EXPECT_LT(worst, 1e-6f) << "explicit strands moved at rest";

  // Fuzziness perturbs the formed wisp's imitators and leaves every explicit strand bit for bit.
  upload(context(), buffers.strandPoints, points);
  auto fuzzy = points;
  reference::fuzziness(layout, fuzzy);
  runAlone(context(), buffers, compute::Pass::Fuzziness);
  const auto gpuFuzzy = engine::readBufferAs<glm::vec4>(context(), buffers.strandPoints);
  EXPECT_TRUE(closeElements(gpuFuzzy, fuzzy, "fuzzy strand point", 2e-6f));
  bool formedMoved = false;
  for (const gpu::StrandGpu& s : layout.strands)
    for (std::uint32_t j = 0; j < s.pointCount; ++j) {
      const std::size_t i = s.firstPoint + j;
      if (s.flags & gpu::kStrandExplicit) EXPECT_EQ(gpuFuzzy[i], points[i]) << "explicit strand point " << i;
      else formedMoved = formedMoved || gpuFuzzy[i] != points[i];
    }
  EXPECT_TRUE(formedMoved) << "the case must exercise fuzziness";
}

// The fused strand formation against the reference chain (spiral roots, imitator offsets,
// fuzziness, the walk, spline expansion, head collision), with and without the head: it places
// every root itself (its roots buffer starts as garbage), explicit strands as given.
TEST_F(ExplicitStrandsLockstep, FusedFormationMatchesTheChain) {
  const compute::ScalpPatch patch = capPatch();
  MixedHair hair = makeMixedHair(patch);
  const compute::HairLayout& layout = hair.layout;
  HairBuffers buffers(context(), layout, patch);
  const HeadCase headCase(context());

  const auto roots = reference::spiralRoots(layout, patch);
  const auto frames = reference::skeletonFrames(layout, roots);
  upload(context(), buffers.frames, frames);
  const ReferenceChain chain = referenceChain(layout, roots, frames, headCase);
  const auto& [strandPoints, expanded, walked, renderPoints] = chain;

  gpu::StrandRootGpu garbage{};
  garbage.position = garbage.normal = glm::vec4(-7.0f);
  for (const bool collide : {false, true}) {
    SCOPED_TRACE(collide ? "with the head" : "without a head");
    const compute::StrandFormationPass pass(context(), buffers, collide ? &headCase.sdf : nullptr, headCase.margin);
    upload(context(), buffers.roots, std::vector<gpu::StrandRootGpu>(roots.size(), garbage));
    context().submitAndWait([&](VkCommandBuffer cmd) { pass.record(cmd, true); });
    EXPECT_TRUE(closeElements(engine::readBufferAs<gpu::StrandRootGpu>(context(), buffers.roots), roots,
                              "strand root", 2e-6f));
    const auto gpuPoints = engine::readBufferAs<glm::vec4>(context(), buffers.strandPoints);
    // With the head the walk pushes the formed strands' points out of it; explicit strands' are
    // left as given at rest.
    EXPECT_TRUE(closeElements(gpuPoints, collide ? walked : strandPoints, "strand point", collide ? 3e-5f : 2e-6f));
    EXPECT_TRUE(closeElements(buffers.readRenderPoints(context()), collide ? renderPoints : expanded, "render point",
                              collide ? 3e-5f : 5e-6f));
    float worst = 0.0f;
    for (const gpu::StrandGpu& s : layout.strands) {
      if (!(s.flags & gpu::kStrandExplicit)) continue;
      const std::vector<glm::vec3> given = givenPoints(hair, s);
      for (std::uint32_t j = 0; j < s.pointCount; ++j)
        worst = std::max(worst, glm::length(glm::vec3(gpuPoints[s.firstPoint + j]) - given[j]));
    }
    EXPECT_LT(worst, 1e-6f) << "explicit strands moved at rest";
  }
  std::size_t pushed = 0;
  for (std::size_t i = 0; i < renderPoints.size(); ++i) pushed += renderPoints[i] != expanded[i] ? 1u : 0u;
  EXPECT_GT(pushed, 0u) << "the case must push render points out of the head";
}

TEST_F(ExplicitStrandsLockstep, ExplicitStrandsFollowAMovedSkeleton) {
  const compute::ScalpPatch patch = capPatch();
  MixedHair hair = makeMixedHair(patch);
  compute::HairLayout moved = hair.layout;
  // The skeletons swing and bend about their roots, as the dynamics would move them.
  for (const gpu::WispGpu& w : moved.wisps) {
    const glm::vec3 root(moved.controlPoints[w.firstControlPoint].position);
    for (std::uint32_t j = 1; j < w.controlPointCount; ++j) {
      glm::vec4& p = moved.controlPoints[w.firstControlPoint + j].position;
      const glm::vec3 d = glm::vec3(p) - root;
      const float angle = 0.3f + 0.05f * static_cast<float>(j);
      p = glm::vec4(root + glm::vec3(d.x * std::cos(angle) - d.y * std::sin(angle),
                                     d.x * std::sin(angle) + d.y * std::cos(angle), d.z),
                    1.0f);
    }
  }
  HairBuffers buffers(context(), moved, patch);
  const auto roots = reference::spiralRoots(moved, patch);
  const auto frames = reference::skeletonFrames(moved, roots);
  upload(context(), buffers.roots, roots);
  upload(context(), buffers.frames, frames);
  const auto points = reference::imitatorOffsets(moved, roots, frames);
  runAlone(context(), buffers, compute::Pass::ImitatorOffsets);
  const auto gpuPoints = engine::readBufferAs<glm::vec4>(context(), buffers.strandPoints);
  EXPECT_TRUE(closeElements(gpuPoints, points, "moved strand point", 2e-6f));

  // Each point keeps its distance to the skeleton point it follows, and the imitators moved.
  float largestMove = 0.0f;
  for (const gpu::StrandGpu& s : moved.strands) {
    if (!(s.flags & gpu::kStrandExplicit) || s.imitatorIndex == 0) continue;
    const gpu::WispGpu& w = moved.wisps[s.wisp];
    const std::vector<glm::vec3> given = givenPoints(hair, s);
    for (std::uint32_t j = 1; j < s.pointCount; ++j) {
      const glm::vec4 o = moved.explicitOffsets[s.firstPoint + j];
      const auto followed = static_cast<std::uint32_t>(o.w);
      const glm::vec3 restSkeleton(hair.layout.controlPoints[w.firstControlPoint + followed].position);
      const glm::vec3 movedSkeleton(moved.controlPoints[w.firstControlPoint + followed].position);
      const glm::vec3 p(gpuPoints[s.firstPoint + j]);
      EXPECT_NEAR(glm::length(p - movedSkeleton), glm::length(given[j] - restSkeleton), 2e-6f)
          << "strand " << &s - moved.strands.data() << ", point " << j;
      largestMove = std::max(largestMove, glm::length(p - given[j]));
    }
  }
  EXPECT_GT(largestMove, 0.01f) << "the imitators must follow the moved skeleton";
}

} // namespace
} // namespace hs::test
