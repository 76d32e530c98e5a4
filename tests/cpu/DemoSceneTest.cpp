// The built-in demo: big enough to look like hair, every stroke survives the capture a pen stroke
// goes through, curls come out as helices, and it is a valid, deterministic scene file.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <span>

#include "DemoScene.h"
#include "PreparedScene.h"
#include "Head.h"
#include "Scene.h"
#include "SceneFile.h"
#include "StrokeCapture.h"

namespace hs::compute {
namespace {

// Built once: generating the demo builds the procedural head.
const Scene& demo() {
  static const Scene scene = makeDemoScene();
  return scene;
}

TEST(DemoScene, IsLargeEnough) {
  const Scene& scene = demo();
  // Enough overlapping wisps that no scalp shows between them from any side.
  EXPECT_GE(scene.wisps.size(), 130u);
  std::uint64_t strands = 0;
  for (const WispDesc& w : scene.wisps) {
    strands += w.strandCount;
    EXPECT_LE(w.strandCount, 200u);
  }
  EXPECT_GE(strands, 12000u);
  EXPECT_LE(strands, kMaxSceneStrands);
  EXPECT_EQ(scene.head.kind, HeadDesc::Kind::Builtin);
}

TEST(DemoScene, WispsAreRawStrokesFromRealisticCameras) {
  for (std::size_t i = 0; i < demo().wisps.size(); ++i) {
    SCOPED_TRACE("wisp " + std::to_string(i));
    const WispDesc& w = demo().wisps[i];
    ASSERT_TRUE(w.stroke.has_value());
    EXPECT_TRUE(w.controlPoints.empty());
    EXPECT_EQ(w.stroke->camera.width, 1280);
    EXPECT_EQ(w.stroke->camera.height, 720);
    ASSERT_GE(w.stroke->samples.size(), 2u);
    for (std::size_t k = 1; k < w.stroke->samples.size(); ++k)
      EXPECT_GE(w.stroke->samples[k].time, w.stroke->samples[k - 1].time);
  }
}

TEST(DemoScene, EveryStrokeCapturesAndCurlsBecomeHelices) {
  const Scene& scene = demo();
  const std::unique_ptr<Head> head = makeProceduralHead();
  const ScalpPatch patch = ScalpPatch::fit(*head, scene.head.scalp);
  const StrokeCapture capture(*head, patch, scene.style, scene.capture);

  std::size_t curled = 0;
  std::size_t fuzzy = 0;
  std::size_t fanning = 0;
  for (std::size_t i = 0; i < scene.wisps.size(); ++i) {
    SCOPED_TRACE("wisp " + std::to_string(i));
    CapturedWisp wisp;
    try {
      wisp = capture.capture(*scene.wisps[i].stroke);
    } catch (const CaptureError& e) {
      ADD_FAILURE() << "capture failed: " << e.what();
      continue;
    }
    ASSERT_GE(wisp.points.size(), 2u);
    EXPECT_GE(wisp.rootUV.x, 0.0f);
    EXPECT_LE(wisp.rootUV.x, 1.0f);
    EXPECT_GE(wisp.rootUV.y, 0.0f);
    EXPECT_LE(wisp.rootUV.y, 1.0f);
    if (wisp.loopCount >= 1) ++curled;
    float maxFuzziness = 0.0f;
    for (const CapturedPoint& p : wisp.points) maxFuzziness = std::max(maxFuzziness, p.fuzziness);
    if (maxFuzziness > 0.4f) ++fuzzy;
    EXPECT_LE(maxFuzziness, 0.5f) << "fuzzy wisps fray a little, they are not steel wool";
    if (wisp.points.back().closeness > wisp.points.front().closeness * 1.5f) ++fanning;
  }
  EXPECT_GE(curled, 12u);
  EXPECT_GE(fuzzy, 3u);
  EXPECT_GE(fanning, 3u);
}

TEST(DemoScene, RoundTripsThroughJson) {
  const std::string text = sceneToJson(demo());
  const Scene back = parseScene(text, "demo.json");
  ASSERT_EQ(back.wisps.size(), demo().wisps.size());
  for (std::size_t i = 0; i < back.wisps.size(); ++i) {
    const WispDesc& a = demo().wisps[i];
    const WispDesc& b = back.wisps[i];
    ASSERT_TRUE(b.stroke.has_value());
    EXPECT_EQ(a.strandCount, b.strandCount);
    EXPECT_EQ(a.seed, b.seed);
    EXPECT_EQ(a.stroke->camera.eye, b.stroke->camera.eye);
    ASSERT_EQ(a.stroke->samples.size(), b.stroke->samples.size());
    for (std::size_t k = 0; k < a.stroke->samples.size(); ++k) {
      const StrokeSample& sa = a.stroke->samples[k];
      const StrokeSample& sb = b.stroke->samples[k];
      ASSERT_TRUE(sa.screen == sb.screen && sa.pressure == sb.pressure && sa.tiltX == sb.tiltX &&
                  sa.tiltY == sb.tiltY && sa.time == sb.time)
          << "wisp " << i << " sample " << k;
    }
  }
  EXPECT_EQ(sceneToJson(back), text);
}

TEST(DemoScene, IsDeterministic) {
  EXPECT_EQ(sceneToJson(makeDemoScene()), sceneToJson(demo()));
}

} // namespace
} // namespace hs::compute

namespace hs::compute {
namespace {

const Scene& keyFrameDemo() {
  static const Scene scene = makeDemoKeyFrameScene();
  return scene;
}

float polylineLength(std::span<const gpu::ControlPointGpu> nodes) {
  float length = 0.0f;
  for (std::size_t j = 1; j < nodes.size(); ++j)
    length += glm::distance(glm::vec3(nodes[j].position), glm::vec3(nodes[j - 1].position));
  return length;
}

TEST(DemoKeyFrameScene, ChangesTheFringeThenGrowsThenChangesStyle) {
  const Scene& scene = keyFrameDemo();
  ASSERT_EQ(scene.keyFrames.keys.size(), 3u);
  const KeyFrameDesc& fringe = scene.keyFrames.keys[0];
  EXPECT_FALSE(fringe.wisps);
  // Only the fringe is re-sketched: a few wisps, not the hairstyle.
  EXPECT_GE(fringe.replace.size(), 3u);
  EXPECT_LE(fringe.replace.size() + fringe.remove.size() + fringe.add.size(), scene.wisps.size() / 5);
  EXPECT_FALSE(scene.keyFrames.keys[1].wisps);
  EXPECT_GE(scene.keyFrames.keys[1].replace.size(), scene.wisps.size() / 2);
  ASSERT_TRUE(scene.keyFrames.keys[2].wisps);
  EXPECT_GE(scene.keyFrames.keys[2].wisps->size(), 100u);

  const PreparedScene prepared = prepareScene(scene, "key-frame demo");
  ASSERT_TRUE(prepared.keyFrames);
  const KeyFrameTimeline& timeline = *prepared.keyFrames;
  EXPECT_EQ(timeline.keyCount(), 4u);
  // The hair grows from key 1 to key 2: longer on average by centimetres.
  double grown = 0.0;
  std::size_t both = 0;
  for (std::uint32_t t = 0; t < timeline.trackCount(); ++t) {
    const KeyFrameTrack& track = timeline.tracks[t];
    if (track.firstKey > 1 || track.lastKey < 2) continue;
    grown += polylineLength(timeline.nodes(2, t)) - polylineLength(timeline.nodes(1, t));
    ++both;
  }
  ASSERT_GT(both, 100u);
  EXPECT_GT(grown / static_cast<double>(both), 0.02);
}

TEST(DemoKeyFrameScene, RoundTripsThroughJsonAndIsDeterministic) {
  const std::string text = sceneToJson(keyFrameDemo());
  EXPECT_EQ(sceneToJson(parseScene(text, "demo-keyframes.json")), text);
  EXPECT_EQ(sceneToJson(makeDemoKeyFrameScene()), text);
}

} // namespace
} // namespace hs::compute
