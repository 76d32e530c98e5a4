// The frame recorder's lean command buffer: in the steady state every batch of a frame records at
// most four passes — physics, key frames, the hybrid and the hairstyle at rest — with the force
// field only while a stroke acts; the list Frame::passes() gives is the one the timer marks. And
// the held end of a key-frame timeline is formed once.
#include <algorithm>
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
#include "RenderedFrame.h"
#include "WispFormation.h"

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

// The gusty scene as two keys of the same hairstyle, 30 in-betweens apart; the hybrid at `weight`.
compute::Scene keyedScene(const compute::Scene& scene, float weight) {
  compute::Scene keyed = scene;
  compute::KeyFrameDesc key1;
  key1.inbetweens = 30;
  key1.wisps = scene.wisps;
  keyed.keyFrames.keys = {key1};
  keyed.keyFrames.physicsWeight = weight;
  return keyed;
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
  for (const float weight : {0.0f, 0.5f}) {
    SCOPED_TRACE(weight > 0.0f ? "the hybrid" : "key frames");
    const compute::Scene keyed = keyedScene(scene, weight);
    compute::PreparedScene prepared = compute::prepareScene(keyed, "passes test");
    const compute::HeadDistanceBuffers sdf(context(), *prepared.distance);
    const compute::Frame frame(context(), prepared, keyed, compute::Frame::Motion::KeyFrames, sdf, 0.001f);
    for (const std::uint64_t f : {0u, 6u, 14u, 29u}) {
      const V passes = passesOf(frame, f);
      EXPECT_LE(passes.size(), 4u) << "frame " << f;
      const V pure{"key frames", "skeleton frames", "strand formation"};
      const V gusty{"force field", "key frames", "dynamics", "strand formation"};
      const V calm{"key frames", "dynamics", "strand formation"};
      EXPECT_EQ(passes, weight == 0.0f ? pure : f == 14u ? gusty : calm);
    }
  }
}

// Past the last key the timeline holds it: every such frame forms the same hair, so after one of
// them the picture's next frames record no compute pass, and come out the same. Frames before the
// end and the hybrid are formed every time.
TEST_F(FramePassesTest, TheHeldEndOfAKeyFrameTimelineIsFormedOnce) {
  const auto head = compute::makeProceduralHead();
  const compute::Scene scene = keyedScene(gustyScene(*head), 0.0f);
  compute::PreparedScene prepared = compute::prepareScene(scene, "passes test");
  const std::uint64_t end = prepared.keyFrames->keyStarts.back();
  {
    const compute::HeadDistanceBuffers sdf(context(), *prepared.distance);
    const compute::Frame frame(context(), prepared, scene, compute::Frame::Motion::KeyFrames, sdf, 0.001f);
    const auto play = [&](std::uint64_t f) {
      context().submitAndWait([&](VkCommandBuffer cmd) { frame.record(cmd, nullptr, f); });
      return frame.batches().front().formation->buffers().readRenderPoints(context());
    };
    const std::vector<glm::vec4> atEnd = play(end);
    EXPECT_EQ(play(end + 5), atEnd) << "a held frame forms the last key's hair, bit for bit";
    EXPECT_NE(play(end - 1), atEnd);
    EXPECT_TRUE(frame.holds(end + 3, end));
    EXPECT_TRUE(frame.holds(end - 2, end - 2));
    EXPECT_FALSE(frame.holds(end, end - 1));
    EXPECT_FALSE(frame.holds(end - 1, end - 2));
  }

  app::RenderedFrame rendered(context(), prepared, scene, app::PictureOptions{{64, 48}}, true);
  // By default a frame is timed as a whole: two timestamps, one time.
  const std::vector<engine::PassTime> whole = rendered.runAnimationFrame(0, scene.render.camera, app::RenderStyle{});
  ASSERT_EQ(whole.size(), 1u);
  EXPECT_EQ(whole.front().name, app::RenderedFrame::kFrameTime);
  EXPECT_GT(whole.front().milliseconds, 0.0);
  rendered.setPassTimes(true);
  const auto names = [](const std::vector<engine::PassTime>& times) {
    std::vector<std::string> out;
    for (const engine::PassTime& t : times) out.push_back(t.name);
    return out;
  };
  const auto run = [&](std::uint64_t f) {
    return names(rendered.runAnimationFrame(static_cast<std::uint32_t>(f), scene.render.camera, app::RenderStyle{}));
  };
  const std::vector<std::string> formed = run(end);
  EXPECT_NE(std::find(formed.begin(), formed.end(), "strand formation"), formed.end());
  const std::vector<std::uint8_t> picture = rendered.readPixels();
  // Only the picture's passes (the line strips where lines are drawn, then the render).
  std::vector<std::string> picturePasses;
  for (compute::Pass p : rendered.picturePasses()) picturePasses.emplace_back(compute::passName(p));
  ASSERT_FALSE(picturePasses.empty());
  EXPECT_EQ(picturePasses.back(), "render");
  EXPECT_EQ(run(end + 4), picturePasses);
  EXPECT_EQ(rendered.readPixels(), picture);
  const std::vector<std::string> before = run(end - 1);
  EXPECT_NE(std::find(before.begin(), before.end(), "key frames"), before.end());

  const compute::Scene hybridScene = keyedScene(gustyScene(*head), 0.5f);
  compute::PreparedScene hybridPrepared = compute::prepareScene(hybridScene, "passes test");
  const compute::HeadDistanceBuffers sdf(context(), *hybridPrepared.distance);
  const compute::Frame hybrid(context(), hybridPrepared, hybridScene, compute::Frame::Motion::KeyFrames, sdf, 0.001f);
  EXPECT_FALSE(hybrid.holds(end + 3, end));
  EXPECT_FALSE(hybrid.holds(end, end));
}

} // namespace
} // namespace hs::test
