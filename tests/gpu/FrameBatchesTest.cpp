// Frame batches: a hairstyle split into batches of whole wisps (to pass the storage-binding limit)
// must animate exactly as the unsplit one. Batches run the same kernels on the same per-wisp data,
// so every render point matches bit for bit; the partition must cover every wisp once, in order,
// each batch within the limit.
#include <cstring>

#include <gtest/gtest.h>

#include "ComputePass.h"
#include "GpuTest.h"
#include "Frame.h"
#include "HairSlices.h"
#include "Head.h"
#include "HeadDistanceBuffers.h"
#include "PhysicsFixtures.h"
#include "Simulation.h"
#include "WispFormation.h"

namespace hs::test {
namespace {

class FrameBatchesTest : public GpuTest {};

compute::Scene windyScene(const compute::Head& head, bool fullStrands) {
  compute::Scene scene = makePhysicsScene(head);
  scene.physics.fullStrands = fullStrands;
  scene.forceStrokes.push_back(acrossTheHead(scene, head, 300.0f, 0.0f));
  return scene;
}

// Render points of every batch, in wisp order, after `frames` physics frames.
std::vector<glm::vec4> animate(engine::Context& context, const compute::Scene& scene, std::uint64_t maxBindingBytes,
                               std::uint32_t frames, std::size_t& batchCount) {
  compute::PreparedScene prepared = compute::prepareScene(scene, "batches test");
  compute::HeadDistanceBuffers head(context, *prepared.distance);
  const compute::Frame frame(context, prepared, scene, compute::Frame::Motion::Physics, head, 0.001f, maxBindingBytes);
  EXPECT_TRUE(prepared.head) << "the head is given back after the batches are built";
  batchCount = frame.batches().size();
  for (std::uint32_t f = 0; f < frames; ++f)
    context.submitAndWait([&](VkCommandBuffer cmd) { frame.record(cmd, nullptr, f); });
  std::vector<glm::vec4> points;
  for (const auto& b : frame.batches()) {
    const auto part = b.formation->buffers().readRenderPoints(context);
    points.insert(points.end(), part.begin(), part.end());
  }
  return points;
}

void expectSplitMatchesWhole(engine::Context& context, bool fullStrands) {
  const auto head = compute::makeProceduralHead();
  const compute::Scene scene = windyScene(*head, fullStrands);
  std::size_t wholeBatches = 0, splitBatches = 0;
  const auto whole = animate(context, scene, 0, 4, wholeBatches);
  // A limit a third of the render points' size forces at least three batches.
  const std::uint64_t limit = whole.size() * sizeof(glm::vec4) / 3;
  const auto split = animate(context, scene, limit, 4, splitBatches);
  EXPECT_EQ(wholeBatches, 1u);
  EXPECT_GE(splitBatches, 3u);
  ASSERT_EQ(split.size(), whole.size());
  for (std::size_t i = 0; i < whole.size(); ++i)
    ASSERT_EQ(std::memcmp(&split[i], &whole[i], sizeof(glm::vec4)), 0)
        << "render point " << i << ": split (" << split[i].x << ", " << split[i].y << ", " << split[i].z
        << ") vs whole (" << whole[i].x << ", " << whole[i].y << ", " << whole[i].z << ")";
}

TEST_F(FrameBatchesTest, SplitSkeletonHairAnimatesBitForBitAsWhole) { expectSplitMatchesWhole(context(), false); }

TEST_F(FrameBatchesTest, SplitFullStrandHairAnimatesBitForBitAsWhole) { expectSplitMatchesWhole(context(), true); }

TEST_F(FrameBatchesTest, PartitionCoversEveryWispOnceWithinTheLimit) {
  const auto head = compute::makeProceduralHead();
  const compute::Scene scene = makePhysicsScene(*head);
  const compute::PreparedScene prepared = compute::prepareScene(scene, "batches test");
  const compute::HairLayout& layout = prepared.layout;
  const std::uint64_t limit = std::uint64_t{layout.renderPointCount} * sizeof(glm::vec4) / 4;
  const auto ranges = compute::partitionWisps(layout, limit, false);
  ASSERT_GE(ranges.size(), 4u);
  std::uint32_t next = 0, strands = 0, renderPoints = 0;
  for (const compute::WispRange& r : ranges) {
    ASSERT_EQ(r.first, next) << "ranges are consecutive";
    ASSERT_GT(r.count, 0u);
    next += r.count;
    const compute::HairLayout slice = compute::sliceLayout(layout, r);
    EXPECT_LE(std::uint64_t{slice.renderPointCount} * sizeof(glm::vec4), limit);
    for (std::uint32_t s = 0; s < slice.strandCount(); ++s) {
      const gpu::StrandGpu& a = slice.strands[s];
      const gpu::StrandGpu& b = layout.strands[strands + s];
      EXPECT_EQ(a.wisp + r.first, b.wisp);
      EXPECT_EQ(a.pointCount, b.pointCount);
      EXPECT_EQ(a.firstRenderPoint + renderPoints, b.firstRenderPoint);
      EXPECT_EQ(a.thicknessScale, b.thicknessScale);
    }
    strands += slice.strandCount();
    renderPoints += slice.renderPointCount;
  }
  EXPECT_EQ(next, layout.wispCount());
  EXPECT_EQ(strands, layout.strandCount());
  EXPECT_EQ(renderPoints, layout.renderPointCount);
  EXPECT_THROW(compute::partitionWisps(layout, 64, false), std::invalid_argument) << "a wisp larger than the limit";
}

// The workgroup-size variant of `bench` changes only how invocations are grouped: the hair after
// several frames is bit for bit the default's (whose kernels the lockstep tests check).
TEST_F(FrameBatchesTest, WorkgroupSizeVariantsAnimateBitForBitAsTheDefault) {
  const auto head = compute::makeProceduralHead();
  const compute::Scene scene = windyScene(*head, false);
  std::size_t batches = 0;
  const auto expected = animate(context(), scene, 0, 3, batches);
  for (std::uint32_t size : {8u, 128u}) {
    compute::ComputePass::setWorkgroupSize(size);
    const auto points = animate(context(), scene, 0, 3, batches);
    compute::ComputePass::setWorkgroupSize(0);
    ASSERT_EQ(points.size(), expected.size());
    for (std::size_t i = 0; i < points.size(); ++i)
      ASSERT_EQ(std::memcmp(&points[i], &expected[i], sizeof(glm::vec4)), 0)
          << "workgroup size " << size << ": render point " << i;
  }
  EXPECT_EQ(compute::ComputePass::workgroupSize(), gpu::kWorkgroupSize);
}

// A bare head (no wisps yet, as the window starts with --blank) is one batch of no hair, whatever
// the motion: its frames record and submit cleanly.
TEST_F(FrameBatchesTest, ABareHeadIsOneBatchOfNoHair) {
  const auto head = compute::makeProceduralHead();
  compute::Scene scene = windyScene(*head, false);
  scene.wisps.clear();
  compute::PreparedScene prepared = compute::prepareScene(scene, "bare head");
  compute::HeadDistanceBuffers distance(context(), *prepared.distance);
  for (const auto motion : {compute::Frame::Motion::Rest, compute::Frame::Motion::Physics}) {
    const compute::Frame frame(context(), prepared, scene, motion, distance, 0.001f);
    ASSERT_EQ(frame.batches().size(), 1u);
    EXPECT_EQ(frame.strandCount(), 0u);
    for (std::uint32_t f = 0; f < 2; ++f)
      context().submitAndWait([&](VkCommandBuffer cmd) { frame.record(cmd, nullptr, f); });
  }
}

} // namespace
} // namespace hs::test
