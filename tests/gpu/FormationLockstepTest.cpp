// Lockstep tests: each formation pass runs alone on the GPU from inputs computed by the CPU
// reference, and its output is compared element by element with the reference step; the fused
// strand formation is compared with the reference chain of the steps it fuses.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>

#include <gtest/gtest.h>

#include "Buffer.h"
#include "CollisionReference.h"
#include "FormationFixtures.h"
#include "FormationPass.h"
#include "FormationReference.h"
#include "GpuTest.h"
#include "HairBuffers.h"
#include "Head.h"
#include "HeadDistanceBuffers.h"
#include "HeadDistanceField.h"

namespace hs::test {
namespace {

using compute::HairBuffers;
namespace reference = compute::reference;

struct Case {
  const char* name;
  std::vector<std::uint32_t> strands;
  std::vector<std::uint32_t> points;
  std::uint32_t seed;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

// The case's hair on a cap patch, and the buffers its passes run in.
class FormationLockstep : public GpuTest, public ::testing::WithParamInterface<Case> {
protected:
  void SetUp() override {
    GpuTest::SetUp();
    const Case& c = GetParam();
    mHair.emplace(makeTestHair(patch, c.strands, c.points, c.seed));
    mBuffers.emplace(context(), mHair->layout, patch);
  }
  const compute::ScalpPatch patch = capPatch();
  std::optional<TestHair> mHair;
  std::optional<HairBuffers> mBuffers;
};

TEST_P(FormationLockstep, EveryPassMatchesItsReference) {
  const compute::HairLayout& layout = mHair->layout;
  HairBuffers& buffers = *mBuffers;

  // Spiral roots.
  const auto roots = reference::spiralRoots(layout, patch);
  EXPECT_TRUE(kernelMatches(context(), buffers, compute::Pass::SpiralRoots, buffers.roots, roots, "strand root", 2e-6f));

  // Skeleton frames, from the reference roots.
  upload(context(), buffers.roots, roots);
  const auto frames = reference::skeletonFrames(layout, roots);
  EXPECT_TRUE(kernelMatches(context(), buffers, compute::Pass::SkeletonFrames, buffers.frames, frames, "frame", 2e-5f));

  // Imitator offsets, from the reference frames.
  upload(context(), buffers.frames, frames);
  const auto offsetPoints = reference::imitatorOffsets(layout, roots, frames);
  EXPECT_TRUE(kernelMatches(context(), buffers, compute::Pass::ImitatorOffsets, buffers.strandPoints, offsetPoints,
                            "strand point", 2e-6f));

  // Fuzziness, in place on the reference offsets.
  upload(context(), buffers.strandPoints, offsetPoints);
  auto fuzzyPoints = offsetPoints;
  reference::fuzziness(layout, fuzzyPoints);
  EXPECT_TRUE(kernelMatches(context(), buffers, compute::Pass::Fuzziness, buffers.strandPoints, fuzzyPoints,
                            "fuzzy strand point", 2e-6f));
  if (layout.strandCount() > layout.wispCount()) {
    EXPECT_NE(fuzzyPoints, offsetPoints) << "the case must exercise fuzziness";
  }

  // Spline expansion, from the reference fuzzy points.
  upload(context(), buffers.strandPoints, fuzzyPoints);
  const auto renderPoints = reference::splineExpand(layout, fuzzyPoints);
  EXPECT_TRUE(kernelMatches(context(), buffers, compute::Pass::SplineExpand, buffers.renderPoints, renderPoints,
                            "render point", 5e-6f));
}

// The fused strand formation against the reference chain (imitator offsets -> fuzziness -> the walk
// along each strand, pushing control points out of the head -> spline expansion -> head
// collision), from the same reference frames, with the HeadCase. Placing the roots, the pass puts
// every strand's on the patch itself (its roots buffer starts as garbage and must end as the
// reference's); else it reads the reference's.
TEST_P(FormationLockstep, FusedStrandFormationMatchesTheChain) {
  const compute::HairLayout& layout = mHair->layout;
  HairBuffers& buffers = *mBuffers;
  const HeadCase headCase(context());
  const compute::HeadDistanceField& field = headCase.field;
  const compute::HeadDistanceBuffers& sdf = headCase.sdf;
  const float margin = headCase.margin;

  const auto roots = reference::spiralRoots(layout, patch);
  const auto frames = reference::skeletonFrames(layout, roots);
  gpu::StrandRootGpu garbage{};
  garbage.position = garbage.normal = glm::vec4(-7.0f);
  upload(context(), buffers.frames, frames);
  // With the head, the walk along each strand first pushes its control points out of it.
  const ReferenceChain chain = referenceChain(layout, roots, frames, headCase);
  const auto& [strandPoints, expanded, walked, renderPoints] = chain;

  for (const bool collide : {false, true})
    for (const bool placeRoots : {true, false}) {
      SCOPED_TRACE(std::string(collide ? "with the head" : "without a head") +
                   (placeRoots ? ", placing the roots" : ", reading the roots"));
      const compute::StrandFormationPass pass(context(), buffers, collide ? &sdf : nullptr, margin);
      upload(context(), buffers.roots, placeRoots ? std::vector<gpu::StrandRootGpu>(roots.size(), garbage) : roots);
      context().submitAndWait([&](VkCommandBuffer cmd) { pass.record(cmd, placeRoots); });
      EXPECT_TRUE(closeElements(engine::readBufferAs<gpu::StrandRootGpu>(context(), buffers.roots), roots,
                                "strand root", 2e-6f));
      // Pushing divides by slopes as small as 1/4 (HeadCollisionLockstepTest): a wider tolerance.
      EXPECT_TRUE(closeElements(engine::readBufferAs<glm::vec4>(context(), buffers.strandPoints),
                                collide ? walked : strandPoints, "strand point", collide ? 3e-5f : 2e-6f));
      EXPECT_TRUE(closeElements(buffers.readRenderPoints(context()),
                                collide ? renderPoints : expanded, "render point", collide ? 3e-5f : 5e-6f));
    }
  std::size_t startedInside = 0, points = 0, controlInside = 0;
  for (const gpu::StrandGpu& s : layout.strands) {
    for (std::uint32_t k = 1; k < s.renderPointCount; ++k, ++points)
      startedInside += field.distance(glm::vec3(expanded[s.firstRenderPoint + k])) < margin ? 1u : 0u;
    for (std::uint32_t j = 1; j < s.pointCount; ++j)
      controlInside += field.distance(glm::vec3(strandPoints[s.firstPoint + j])) < margin ? 1u : 0u;
  }
  EXPECT_GT(startedInside * 10, points) << "the case must put render points inside the margin";
  EXPECT_GT(controlInside, 0u) << "the case must put control points inside the margin";
}

// The hairstyle's skeletons bent progressively about their roots and stretched by 8 %: every
// segment changes length, the imitators' more on the outside of the bend.
compute::HairLayout bentAndStretched(const compute::HairLayout& layout) {
  compute::HairLayout bent = layout;
  for (const gpu::WispGpu& w : layout.wisps) {
    const glm::vec3 root(layout.controlPoints[w.firstControlPoint].position);
    glm::vec3 previous = root, moved = root;
    for (std::uint32_t j = 1; j < w.controlPointCount; ++j) {
      const glm::vec3 p(layout.controlPoints[w.firstControlPoint + j].position);
      const float angle = 0.15f * static_cast<float>(j);
      const glm::vec3 d = 1.08f * (p - previous);
      const glm::vec3 turned(std::cos(angle) * d.x - std::sin(angle) * d.y, std::sin(angle) * d.x + std::cos(angle) * d.y, d.z);
      previous = p;
      moved += turned;
      bent.controlPoints[w.firstControlPoint + j].position = glm::vec4(moved, 1.0f);
    }
  }
  return bent;
}

// With the head the walk pushes each point from where the one before it was put, and neither the
// push nor the turn about the point before it is a smooth function of where it starts (capped
// steps; a point caught in a hollow goes straight out): a point a rounding away can take another
// path out, and the rest of its strand follows. So: at most 1 % of the points beyond `atol`; the
// kernel's own points are held to the walk's invariants (keptInvariants) as well.
::testing::AssertionResult mostlyClose(const std::vector<glm::vec4>& gpu, const std::vector<glm::vec4>& cpu,
                                       const char* name, float atol) {
  std::size_t beyond = 0;
  for (std::size_t i = 0; i < cpu.size(); ++i) {
    const float d = glm::distance(glm::vec3(gpu[i]), glm::vec3(cpu[i]));
    if (!std::isfinite(d)) return ::testing::AssertionFailure() << name << " " << i << ": not finite";
    beyond += d > atol ? 1u : 0u;
  }
  if (beyond * 100 > cpu.size())
    return ::testing::AssertionFailure() << name << ": " << beyond << " of " << cpu.size() << " beyond " << atol;
  return ::testing::AssertionSuccess();
}

float worstLengthError(const compute::HairLayout& layout, const std::vector<glm::vec4>& points,
                       const std::vector<float>& rest) {
  float worst = 0.0f;
  for (const gpu::StrandGpu& s : layout.strands)
    for (std::uint32_t j = 1; j < s.pointCount; ++j) {
      const std::uint32_t i = s.firstPoint + j;
      const float length = glm::length(glm::vec3(points[i]) - glm::vec3(points[i - 1]));
      worst = std::max(worst, std::abs(length - rest[i]) / rest[i]);
    }
  return worst;
}

// The segment lengths: recorded from the hairstyle at rest, then kept on a bent and stretched one,
// by the fused strand formation and by the fuzziness pass of the separate chain, against the
// reference's follow-the-leader; with the head (the HeadCase), every kept point is pushed out of it.
TEST_P(FormationLockstep, KeptLengthsMatchTheReference) {
  const compute::HairLayout& layout = mHair->layout;
  HairBuffers& buffers = *mBuffers;
  const HeadCase head(context());
  const float margin = head.margin;
  const auto roots = reference::spiralRoots(layout, patch);
  const compute::HairLayout bent = bentAndStretched(layout);
  const auto bentFrames = reference::skeletonFrames(bent, roots);

  for (const bool collide : {false, true}) {
    SCOPED_TRACE(collide ? "with the head" : "without a head");
    const compute::HeadDistanceField* h = collide ? &head.field : nullptr;
    auto restPoints = reference::imitatorOffsets(layout, roots, reference::skeletonFrames(layout, roots));
    reference::fuzziness(layout, restPoints);
    std::vector<float> rest;
    reference::walkStrands(layout, restPoints, gpu::kLengthsRecord, rest, h, margin);

    upload(context(), buffers.controlPoints, layout.controlPoints);
    upload(context(), buffers.roots, roots);
    upload(context(), buffers.frames, reference::skeletonFrames(layout, roots));
    const compute::StrandFormationPass pass(context(), buffers, collide ? &head.sdf : nullptr, margin);
    context().submitAndWait([&](VkCommandBuffer cmd) { pass.record(cmd, true, UINT32_MAX, gpu::kLengthsRecord); });
    auto recorded = engine::readBufferAs<float>(context(), buffers.strandRestLengths);
    recorded.resize(layout.strandPointCount);
    for (const gpu::StrandGpu& s : layout.strands) recorded[s.firstPoint] = 0.0f; // a root ends no segment
    EXPECT_TRUE(closeElements(recorded, rest, "rest length", collide ? 3e-5f : 2e-7f));
    upload(context(), buffers.strandRestLengths, rest); // both paths below from the same rest lengths

    auto bentPoints = reference::imitatorOffsets(bent, roots, bentFrames);
    reference::fuzziness(bent, bentPoints);
    const auto freePoints = bentPoints;
    reference::walkStrands(bent, bentPoints, gpu::kLengthsKeep, rest, h, margin);
    if (layout.strandPointCount > layout.strandCount()) {
      EXPECT_GT(worstLengthError(bent, freePoints, rest), 0.05f) << "the case must stretch the strands";
    }
    EXPECT_LT(worstLengthError(bent, bentPoints, rest), collide ? 5e-5f : 1e-5f); // turned points: float rounding
    if (collide) {
      std::size_t inside = 0;
      for (const glm::vec4& p : freePoints) inside += head.field.distance(glm::vec3(p)) < margin ? 1u : 0u;
      EXPECT_GT(inside * 10, freePoints.size()) << "the case must put control points inside the margin";
    }

    upload(context(), buffers.controlPoints, bent.controlPoints);
    upload(context(), buffers.frames, bentFrames);
    context().submitAndWait([&](VkCommandBuffer cmd) { pass.record(cmd, true, UINT32_MAX, gpu::kLengthsKeep); });
    const auto matches = [&](const char* name) {
      const auto gpu = engine::readBufferAs<glm::vec4>(context(), buffers.strandPoints);
      return collide ? mostlyClose(gpu, bentPoints, name, 1e-4f) : closeElements(gpu, bentPoints, name, 5e-6f);
    };
    EXPECT_TRUE(matches("kept strand point (fused)"));
    if (collide) {
      const auto gpuPoints = engine::readBufferAs<glm::vec4>(context(), buffers.strandPoints);
      EXPECT_LT(worstLengthError(bent, gpuPoints, rest), 5e-5f) << "the kernel's kept lengths";
      float closest = 1.0f;
      for (const gpu::StrandGpu& s : bent.strands)
        for (std::uint32_t j = 1; j < s.pointCount; ++j)
          closest = std::min(closest, head.field.distance(glm::vec3(gpuPoints[s.firstPoint + j])));
      EXPECT_GE(closest, margin - 1e-4f) << "every kept point of the kernel's outside the head";
    }
    if (!collide) {
      EXPECT_TRUE(closeElements(buffers.readRenderPoints(context()), reference::splineExpand(bent, bentPoints),
                                "render point of kept strands (fused)", 5e-6f));
    }

    upload(context(), buffers.strandPoints, reference::imitatorOffsets(bent, roots, bentFrames));
    const compute::FormationPass fuzziness(context(), buffers, compute::Pass::Fuzziness, collide ? &head.sdf : nullptr, margin);
    context().submitAndWait([&](VkCommandBuffer cmd) { fuzziness.record(cmd, gpu::kLengthsKeep); });
    EXPECT_TRUE(matches("kept strand point (fuzziness pass)"));
  }
}

// Strands a key frame draws only partly (WispGpu.partialFrom, written by the key-frame kernel):
// scaled toward their roots by partialScale, by the fused formation and by the fuzziness pass of
// the separate chain, as by the reference.
TEST_P(FormationLockstep, PartialStrandsScaleTowardTheirRoots) {
  compute::HairLayout layout = mHair->layout;
  for (std::size_t w = 0; w < layout.wisps.size(); ++w) {
    layout.wisps[w].partialFrom = w % 2 == 0 ? 2u : 0u;
    layout.wisps[w].partialScale = 0.3f;
  }
  HairBuffers& buffers = *mBuffers;
  upload(context(), buffers.wisps, layout.wisps);
  const auto roots = reference::spiralRoots(layout, patch);
  const auto frames = reference::skeletonFrames(layout, roots);
  upload(context(), buffers.roots, roots);
  upload(context(), buffers.frames, frames);
  const auto offsets = reference::imitatorOffsets(layout, roots, frames);
  auto whole = offsets;
  reference::fuzziness(mHair->layout, whole);
  auto partial = offsets;
  reference::fuzziness(layout, partial);
  std::size_t scaled = 0;
  for (const gpu::StrandGpu& st : layout.strands) {
    const std::uint32_t tip = st.firstPoint + st.pointCount - 1;
    const float full = glm::length(glm::vec3(whole[tip] - whole[st.firstPoint]));
    const float drawn = glm::length(glm::vec3(partial[tip] - partial[st.firstPoint]));
    const bool isPartial = layout.wisps[st.wisp].partialFrom != 0 && st.imitatorIndex >= 2;
    EXPECT_NEAR(drawn, isPartial ? 0.3f * full : full, 1e-6f) << "strand " << st.imitatorIndex << " of wisp " << st.wisp;
    scaled += isPartial ? 1u : 0u;
  }
  if (layout.wisps.front().strandCount > 2) {
    EXPECT_GT(scaled, 0u) << "the case must have partial strands";
  }

  const compute::StrandFormationPass pass(context(), buffers, nullptr, 0.0f);
  context().submitAndWait([&](VkCommandBuffer cmd) { pass.record(cmd); });
  EXPECT_TRUE(closeElements(engine::readBufferAs<glm::vec4>(context(), buffers.strandPoints), partial,
                            "partial strand point (fused)", 2e-6f));
  upload(context(), buffers.strandPoints, offsets);
  runAlone(context(), buffers, compute::Pass::Fuzziness);
  EXPECT_TRUE(closeElements(engine::readBufferAs<glm::vec4>(context(), buffers.strandPoints), partial,
                            "partial strand point (fuzziness pass)", 2e-6f));
}

// Key-frame playback's strand streams (WispGpu.keyed): between a key with the wisps' own seeds
// and jitters and a key with others, both keys' fuzziness offsets and width scales are drawn and
// blended, by the fused formation and the separate chain as by the reference; at either end the
// strands are exactly those of a layout built with that key's seed and jitter.
TEST_P(FormationLockstep, KeyedStreamsBlendBothKeys) {
  const Case& c = GetParam();
  const compute::HairLayout& own = mHair->layout;
  // The same hair with every wisp's seed changed (makeTestHair seeds wisp w with seed * 31 + w).
  const TestHair other = makeTestHair(patch, c.strands, c.points, c.seed, false, 4, 7777u);
  HairBuffers& buffers = *mBuffers;
  const auto roots = reference::spiralRoots(own, patch);
  const auto frames = reference::skeletonFrames(own, roots);
  upload(context(), buffers.roots, roots);
  upload(context(), buffers.frames, frames);
  const auto formed = [&](const compute::HairLayout& layout) {
    auto points = reference::imitatorOffsets(layout, roots, frames);
    reference::fuzziness(layout, points);
    return points;
  };
  const auto keyA = formed(own);
  const auto keyB = formed(other.layout);
  for (const float blend : {0.0f, 0.35f, 1.0f}) {
    SCOPED_TRACE(blend);
    compute::HairLayout keyed = own;
    for (std::size_t w = 0; w < keyed.wisps.size(); ++w) {
      gpu::WispGpu& g = keyed.wisps[w];
      g.keyed = 1u;
      g.seedB = other.layout.wisps[w].seed;
      g.jitterA = 0.25f; // WispStyle's default, which makeTestHair keeps
      g.jitterB = 0.25f;
      g.styleBlend = blend;
    }
    const auto expected = formed(keyed);
    if (blend == 0.0f) {
      EXPECT_TRUE(closeElements(expected, keyA, "strand point at key A", 1e-7f, 1e-6f));
    }
    if (blend == 1.0f) {
      EXPECT_TRUE(closeElements(expected, keyB, "strand point at key B", 1e-7f, 1e-6f));
    }
    upload(context(), buffers.wisps, keyed.wisps);
    const compute::StrandFormationPass pass(context(), buffers, nullptr, 0.0f);
    context().submitAndWait([&](VkCommandBuffer cmd) { pass.record(cmd); });
    EXPECT_TRUE(closeElements(engine::readBufferAs<glm::vec4>(context(), buffers.strandPoints), expected,
                              "keyed strand point (fused)", 2e-6f));
    runAlone(context(), buffers, compute::Pass::ImitatorOffsets);
    runAlone(context(), buffers, compute::Pass::Fuzziness);
    EXPECT_TRUE(closeElements(engine::readBufferAs<glm::vec4>(context(), buffers.strandPoints), expected,
                              "keyed strand point (separate)", 2e-6f));
  }
  if (own.strandCount() > own.wispCount()) {
    EXPECT_NE(keyA, keyB) << "the seeds must change the strands";
  }
}

INSTANTIATE_TEST_SUITE_P(
    SeededCases, FormationLockstep,
    ::testing::Values(Case{"single", {1}, {2}, 7u},
                      // 21 strands: not a multiple of the workgroup size, so the bounds guard runs.
                      Case{"odd", {1, 7, 13}, {2, 5, 9}, 11u},
                      Case{"many", {64, 3, 100, 29, 1, 50}, {12, 3, 30, 7, 2, 64}, 12345u}),
    [](const ::testing::TestParamInfo<Case>& param) { return std::string(param.param.name); });

} // namespace
} // namespace hs::test
