// The frame recorder's lean command buffer: in the steady state every batch of a frame records at
// most four passes — physics, key frames, the hybrid and the hairstyle at rest — with the force
// field only while a stroke acts. The list Frame::passes() gives is the one the timer marks.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "Frame.h"
#include "GpuTest.h"
#include "GpuTimer.h"
#include "Head.h"
#include "HeadDistanceBuffers.h"
#include "PhysicsFixtures.h"
#include "PreparedScene.h"

namespace hs::test {
namespace {

class FramePassesTest : public GpuTest {
protected:
  // Records frame `f` with a timer; the passes it marked.
  std::vector<std::string> marked(const compute::Frame& frame, std::uint64_t f) {
    engine::GpuTimer timer(context(), frame.timerSlots());
    context().submitAndWait([&](VkCommandBuffer cmd) {
      timer.begin(cmd);
      frame.record(cmd, &timer, f);
    });
    std::vector<std::string> names;
    for (const engine::PassTime& t : timer.passTimes()) names.push_back(t.name);
    return names;
  }
  static std::vector<std::string> named(const std::vector<compute::Pass>& passes) {
    std::vector<std::string> names;
    for (compute::Pass p : passes) names.emplace_back(compute::passName(p));
    return names;
  }
  // The passes of frame `f`, checked against what recording it marks.
  std::vector<std::string> passesOf(const compute::Frame& frame, std::uint64_t f) {
    const std::vector<std::string> listed = named(frame.passes(f));
    EXPECT_EQ(marked(frame, f), listed) << "frame " << f;
    return listed;
  }
};

// A gust from 0.5 s to 0.75 s, frames at 24 fps.
compute::Scene gustyScene(const compute::Head& head) {
  compute::Scene scene = makePhysicsScene(head);
  compute::ForceStrokeDesc gust = acrossTheHead(scene, head, 300.0f, 0.25f);
  gust.startTime = 0.5f;
  scene.forceStrokes.push_back(gust);
  scene.physics.frameRate = 24.0f;
  return scene;
}

TEST_F(FramePassesTest, SteadyFramesRecordAtMostFourPassesAndTheFieldOnlyWhileAStrokeActs) {
  const auto head = compute::makeProceduralHead();
  const compute::Scene scene = gustyScene(*head);
  using V = std::vector<std::string>;
  {
    compute::PreparedScene prepared = compute::prepareScene(scene, "passes test");
    const compute::HeadDistanceBuffers sdf(context(), *prepared.distance);
    const compute::Frame physics(context(), prepared, scene, compute::Frame::Motion::Physics, sdf, 0.001f);
    const V calm{"dynamics", "skeleton frames", "strand formation"};
    const V gusty{"force field", "dynamics", "skeleton frames", "strand formation"};
    EXPECT_EQ(passesOf(physics, 0), calm);
    EXPECT_EQ(passesOf(physics, 6), calm);   // 0.25 s: before the gust
    EXPECT_EQ(passesOf(physics, 14), gusty); // 0.58 s
    EXPECT_EQ(passesOf(physics, 30), calm);  // 1.25 s: the gust is over
    const compute::Frame rest(context(), prepared, scene, compute::Frame::Motion::Rest, sdf, 0.001f);
    EXPECT_EQ(passesOf(rest, 0), (V{"skeleton frames", "strand formation"}));
  }
  compute::Scene keyed = scene;
  compute::KeyFrameDesc key1;
  key1.inbetweens = 30;
  key1.wisps = scene.wisps;
  keyed.keyFrames.keys = {key1};
  for (const float weight : {0.0f, 0.5f}) {
    SCOPED_TRACE(weight > 0.0f ? "the hybrid" : "key frames");
    keyed.keyFrames.physicsWeight = weight;
    compute::PreparedScene prepared = compute::prepareScene(keyed, "passes test");
    const compute::HeadDistanceBuffers sdf(context(), *prepared.distance);
    const compute::Frame frame(context(), prepared, keyed, compute::Frame::Motion::KeyFrames, sdf, 0.001f);
    for (const std::uint64_t f : {0u, 6u, 14u, 29u}) {
      const V passes = passesOf(frame, f);
      EXPECT_LE(passes.size(), 4u) << "frame " << f;
      if (weight == 0.0f) EXPECT_EQ(passes, (V{"key frames", "skeleton frames", "strand formation"}));
      const V gusty{"force field", "key frames", "dynamics", "strand formation"};
      const V calm{"key frames", "dynamics", "strand formation"};
      if (weight > 0.0f) EXPECT_EQ(passes, f == 14u ? gusty : calm);
    }
  }
}

} // namespace
} // namespace hs::test
