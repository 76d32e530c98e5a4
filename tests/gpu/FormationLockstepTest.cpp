// Lockstep tests: each formation pass runs alone on the GPU from inputs computed by the CPU
// reference, and its output is compared element by element with the reference step.
#include <gtest/gtest.h>

#include "Buffer.h"
#include "FormationFixtures.h"
#include "GpuTest.h"
#include "HairBuffers.h"
#include "FormationReference.h"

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

class FormationLockstep : public GpuTest, public ::testing::WithParamInterface<Case> {};

TEST_P(FormationLockstep, EveryPassMatchesItsReference) {
  const compute::ScalpPatch patch = capPatch();
  const Case& c = GetParam();
  TestHair hair = makeTestHair(patch, c.strands, c.points, c.seed);
  const compute::HairLayout& layout = hair.layout;
  HairBuffers buffers(context(), layout, patch);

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

INSTANTIATE_TEST_SUITE_P(
    SeededCases, FormationLockstep,
    ::testing::Values(Case{"single", {1}, {2}, 7u},
                      // 21 strands: not a multiple of the workgroup size, so the bounds guard runs.
                      Case{"odd", {1, 7, 13}, {2, 5, 9}, 11u},
                      Case{"many", {64, 3, 100, 29, 1, 50}, {12, 3, 30, 7, 2, 64}, 12345u}),
    [](const ::testing::TestParamInfo<Case>& param) { return std::string(param.param.name); });

} // namespace
} // namespace hs::test
