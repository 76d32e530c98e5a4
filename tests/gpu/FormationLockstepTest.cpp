// Lockstep tests: each formation pass runs alone on the GPU from inputs computed by the CPU
// reference, and its output is compared element by element with the reference step; the fused
// strand formation is compared with the reference chain of the steps it fuses.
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

// The fused strand formation against the reference chain (imitator offsets -> fuzziness -> spline
// expansion -> head collision), from the same reference roots and frames. The margin is wide (2 cm
// around a head whose skull lies 1.2 cm inside the cap) so that many render points start inside it.
TEST_P(FormationLockstep, FusedStrandFormationMatchesTheChain) {
  const compute::HairLayout& layout = mHair->layout;
  HairBuffers& buffers = *mBuffers;
  static const std::unique_ptr<compute::Head> head = compute::makeProceduralHead();
  const compute::HeadDistanceField field(*head, 64);
  const compute::HeadDistanceBuffers sdf(context(), field);
  const float margin = 0.02f;

  const auto roots = reference::spiralRoots(layout, patch);
  const auto frames = reference::skeletonFrames(layout, roots);
  upload(context(), buffers.roots, roots);
  upload(context(), buffers.frames, frames);
  auto strandPoints = reference::imitatorOffsets(layout, roots, frames);
  reference::fuzziness(layout, strandPoints);
  auto renderPoints = reference::splineExpand(layout, strandPoints);
  const auto expanded = renderPoints;
  reference::headCollision(layout.strands, renderPoints, field, margin);

  for (const bool collide : {false, true}) {
    SCOPED_TRACE(collide ? "with the head" : "without a head");
    const compute::StrandFormationPass pass(context(), buffers, collide ? &sdf : nullptr, margin);
    context().submitAndWait([&](VkCommandBuffer cmd) { pass.record(cmd); });
    EXPECT_TRUE(closeElements(engine::readBufferAs<glm::vec4>(context(), buffers.strandPoints), strandPoints,
                              "strand point", 2e-6f));
    // Collision divides by slopes as small as 1/4 (HeadCollisionLockstepTest): a wider tolerance.
    EXPECT_TRUE(closeElements(buffers.readRenderPoints(context()),
                              collide ? renderPoints : expanded, "render point", collide ? 3e-5f : 5e-6f));
  }
  std::size_t startedInside = 0, points = 0;
  for (const gpu::StrandGpu& s : layout.strands)
    for (std::uint32_t k = 1; k < s.renderPointCount; ++k, ++points)
      startedInside += field.distance(glm::vec3(expanded[s.firstRenderPoint + k])) < margin ? 1u : 0u;
  EXPECT_GT(startedInside * 10, points) << "the case must put render points inside the margin";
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
