// Key-frame playback end to end on the GPU (KeyFramePlayer): a scene of three keys on the built-in
// head — key 1 re-sketches a wisp longer (hair that grows), removes one and adds one; key 2 is a
// whole new hairstyle — prepared like any scene file, then played frame by frame. Every key plays
// back as sketched, in-betweens move smoothly, and the hybrid follows the keys while the wind and
// the head still act.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

#include <gtest/gtest.h>
#include <glm/glm.hpp>

#include "Barriers.h"
#include "Buffer.h"
#include "GpuTest.h"
#include "Frame.h"
#include "HeadDistanceBuffers.h"
#include "HeadDistanceField.h"
#include "KeyFramePlayer.h"
#include "PhysicsFixtures.h"
#include "PreparedScene.h"
#include "WispFormation.h"

namespace hs::test {
namespace {

const compute::Head& builtinHead() {
  static const std::unique_ptr<compute::Head> head = compute::makeProceduralHead();
  return *head;
}

// A wisp like `w` with every point past the root moved by `shift`, pushed out of the head.
compute::WispDesc moved(const compute::WispDesc& w, glm::vec3 shift) {
  compute::WispDesc out = w;
  for (std::size_t j = 1; j < out.controlPoints.size(); ++j)
    out.controlPoints[j].position =
        builtinHead().pushOutside(out.controlPoints[j].position + shift * static_cast<float>(j) / 10.0f, 0.006f);
  return out;
}

compute::Scene makeKeyFrameScene() {
  compute::Scene scene = makePhysicsScene(builtinHead());
  scene.physics.enabled = false;
  const std::vector<compute::WispDesc> key0 = scene.wisps;

  compute::KeyFrameDesc key1;
  key1.inbetweens = 9;
  compute::WispDesc longer = key0[0]; // grows: 24 points to 36, the same path continued
  const glm::vec3 last = longer.controlPoints.back().position;
  const glm::vec3 step = last - longer.controlPoints[longer.controlPoints.size() - 2].position;
  for (int j = 1; j <= 12; ++j) {
    compute::CapturedPoint p = longer.controlPoints.back();
    p.position = builtinHead().pushOutside(last + static_cast<float>(j) * step + glm::vec3(0.0f, -0.002f * static_cast<float>(j), 0.0f), 0.006f);
    longer.controlPoints.push_back(p);
  }
  key1.replace.push_back({0, longer});
  key1.replace.push_back({3, moved(key0[3], {0.03f, 0.0f, 0.04f})});
  key1.remove.push_back(9);
  compute::WispDesc added = key0[6];
  added.rootUV = glm::vec2(0.5f, 0.75f);
  added.controlPoints.clear();
  {
    const compute::ScalpPatch patch = compute::ScalpPatch::fit(builtinHead());
    glm::vec3 p = patch.position(*added.rootUV);
    const glm::vec3 n = patch.normal(*added.rootUV);
    for (int j = 0; j < 16; ++j) {
      added.controlPoints.push_back({p, 0.0008f, 0.0f});
      p = builtinHead().pushOutside(p + 0.01f * glm::normalize(glm::vec3(0, -1, 0) + 0.5f * n), 0.006f);
    }
  }
  key1.add.push_back(added);

  compute::KeyFrameDesc key2;
  key2.inbetweens = 7;
  std::vector<compute::WispDesc> style;
  for (std::size_t i : {1u, 2u, 4u, 5u, 7u, 8u}) style.push_back(moved(key0[i], {-0.03f, 0.02f, -0.02f}));
  key2.wisps = style;

  scene.keyFrames.keys = {key1, key2};
  scene.keyFrames.dragNoise = 0.004f;
  scene.keyFrames.seed = 9;
  return scene;
}

class KeyFrameRig {
public:
  KeyFrameRig(const engine::Context& context, compute::PreparedScene& prepared, const compute::Scene& scene)
      : mContext(context), mHead(context, *prepared.distance),
        mFrame(context, prepared, scene, compute::Frame::Motion::KeyFrames, mHead, scene.physics.collisionMargin),
        mFormation(*mFrame.batches().front().formation), mPlayer(*mFrame.batches().front().player) {}

  void play(std::uint64_t frame) {
    mContext.submitAndWait([&](VkCommandBuffer cmd) { mFrame.record(cmd, nullptr, frame); });
  }
  std::vector<gpu::ControlPointGpu> controlPoints() const {
    return engine::readBufferAs<gpu::ControlPointGpu>(mContext, mFormation.buffers().controlPoints);
  }
  std::vector<gpu::WispGpu> wisps() const { return engine::readBufferAs<gpu::WispGpu>(mContext, mFormation.buffers().wisps); }
  std::vector<glm::vec4> renderPoints() const {
    return mFormation.buffers().readRenderPoints(mContext);
  }
  const compute::KeyFramePlayer& player() const { return mPlayer; }
  const compute::WispFormation& formation() const { return mFormation; }

private:
  const engine::Context& mContext;
  compute::HeadDistanceBuffers mHead;
  compute::Frame mFrame; // one batch: the test hairstyles fit one binding
  const compute::WispFormation& mFormation;
  const compute::KeyFramePlayer& mPlayer;
};

class KeyFramePlayback : public GpuTest {};

TEST_F(KeyFramePlayback, EveryKeyPlaysBackAsSketched) {
  const compute::Scene scene = makeKeyFrameScene();
  compute::PreparedScene prepared = compute::prepareScene(scene, "key-frame test");
  ASSERT_TRUE(prepared.keyFrames);
  const compute::KeyFrameTimeline& timeline = *prepared.keyFrames;
  ASSERT_EQ(timeline.keyCount(), 3u);
  // 10 wisps; key 1 adds one and removes one; key 2 keeps 6 of them: at least 11 tracks.
  EXPECT_GE(timeline.trackCount(), 11u);

  // The captured wisps of each key, as prepareScene made them.
  const auto keyDescs = compute::resolveKeyFrames(scene, "key-frame test");
  KeyFrameRig rig(context(), prepared, scene);
  for (std::uint32_t key = 0; key < timeline.keyCount(); ++key) {
    rig.play(timeline.keyStarts[key]);
    const auto played = rig.controlPoints();
    const auto wisps = rig.wisps();
    std::size_t alive = 0;
    for (std::uint32_t t = 0; t < timeline.trackCount(); ++t) {
      const compute::KeyFrameTrack& track = timeline.tracks[t];
      const auto expected = timeline.nodes(key, t);
      const std::uint32_t first = prepared.layout.wisps[t].firstControlPoint;
      for (std::size_t j = 0; j < expected.size(); ++j)
        ASSERT_LE(glm::length(glm::vec3(played[first + j].position - expected[j].position)), 1e-6f)
            << "key " << key << " track " << t << " node " << j;
      if (key < track.firstKey || key > track.lastKey) {
        for (std::size_t j = 1; j < expected.size(); ++j) // collapsed onto its root
          EXPECT_EQ(glm::vec3(expected[j].position), glm::vec3(expected[0].position));
        continue;
      }
      ++alive;
      // The key's own wisp: its root (u,v), and every sketched point in order among the played nodes.
      const std::uint32_t w = track.wisps[key - track.firstKey];
      const compute::WispDesc& desc = keyDescs[key][w];
      ASSERT_TRUE(desc.rootUV);
      EXPECT_LE(glm::distance(wisps[t].rootUV, *desc.rootUV), 1e-6f) << "key " << key << " track " << t;
      std::size_t next = 0;
      for (std::size_t i = 1; i < desc.controlPoints.size(); ++i) {
        const glm::vec3 want = desc.controlPoints[i].position;
        while (next < expected.size() && glm::distance(glm::vec3(played[first + next].position), want) > 1e-6f) ++next;
        ASSERT_LT(next, expected.size()) << "key " << key << " wisp " << w << " point " << i << " is not played";
      }
    }
    EXPECT_EQ(alive, keyDescs[key].size()) << "every wisp of key " << key << " is on a track";
    for (const glm::vec4& p : rig.renderPoints()) ASSERT_TRUE(std::isfinite(p.x + p.y + p.z + p.w));
  }
}

TEST_F(KeyFramePlayback, InBetweensMoveSmoothlyFromKeyToKey) {
  compute::Scene scene = makeKeyFrameScene();
  compute::PreparedScene prepared = compute::prepareScene(scene, "key-frame test");
  const compute::KeyFrameTimeline& timeline = *prepared.keyFrames;
  KeyFrameRig rig(context(), prepared, scene);
  std::vector<gpu::ControlPointGpu> previous;
  for (std::uint64_t frame = 0; frame < timeline.frameCount(); ++frame) {
    rig.play(frame);
    const auto now = rig.controlPoints();
    if (!previous.empty()) {
      const compute::KeyFrameTimeline::Position at = timeline.at(frame - 1); // the step's transition
      const float steps = static_cast<float>(timeline.keyStarts[at.transition + 1] - timeline.keyStarts[at.transition]);
      for (std::uint32_t t = 0; t < timeline.trackCount(); ++t) {
        const auto a = timeline.nodes(at.transition, t);
        const auto b = timeline.nodes(at.transition + 1, t);
        const std::uint32_t first = prepared.layout.wisps[t].firstControlPoint;
        for (std::size_t j = 0; j < a.size(); ++j) {
          // At most twice the linear step (the eased peak) plus the drag noise's change over a frame
          // and its fade; roots moving on the scalp follow the patch, within a few percent.
          const float distance = glm::distance(glm::vec3(a[j].position), glm::vec3(b[j].position));
          const float bound = 2.2f * distance / steps + 2.0f * scene.keyFrames.dragNoise * (3.1416f / steps + 0.21f) + 1e-6f;
          ASSERT_LE(glm::distance(glm::vec3(now[first + j].position), glm::vec3(previous[first + j].position)), bound)
              << "frame " << frame << " track " << t << " node " << j;
        }
      }
    }
    previous = now;
  }
  // Halfway through the first transition the hair is neither key.
  rig.play(timeline.keyStarts[1] / 2);
  const auto middle = rig.controlPoints();
  const std::uint32_t first = prepared.layout.wisps[3].firstControlPoint; // wisp 3 moves in key 1
  const std::size_t tip = prepared.layout.wisps[3].controlPointCount - 1;
  EXPECT_GT(glm::distance(glm::vec3(middle[first + tip].position), glm::vec3(timeline.nodes(0, 3)[tip].position)), 0.005f);
  EXPECT_GT(glm::distance(glm::vec3(middle[first + tip].position), glm::vec3(timeline.nodes(1, 3)[tip].position)), 0.005f);
}

struct OffPath {
  float largest = 0.0f;
  float mean = 0.0f;
};

// How far the hybrid's skeletons are from the pure key frames' over the timeline.
OffPath hybridOffPath(const engine::Context& context, float physicsWeight, bool wind) {
  compute::Scene pureScene = makeKeyFrameScene();
  pureScene.keyFrames.dragNoise = 0.0f;
  compute::Scene hybridScene = pureScene;
  hybridScene.keyFrames.physicsWeight = physicsWeight;
  hybridScene.physics.fieldFalloffCells = 2;
  if (wind) hybridScene.forceStrokes.push_back(acrossTheHead(hybridScene, builtinHead(), 300.0f, 0.0f));
  compute::PreparedScene pure = compute::prepareScene(pureScene, "pure key frames");
  compute::PreparedScene hybrid = compute::prepareScene(hybridScene, "hybrid");
  KeyFrameRig pureRig(context, pure, pureScene);
  KeyFrameRig hybridRig(context, hybrid, hybridScene);
  EXPECT_TRUE(hybridRig.player().hybrid());

  float largest = 0.0f;
  double sum = 0.0;
  std::size_t count = 0;
  for (std::uint64_t frame = 0; frame < pure.keyFrames->frameCount(); ++frame) {
    pureRig.play(frame);
    hybridRig.play(frame);
    if (wind && frame == 0) { // the wind is on
      float strongest = 0.0f;
      for (const glm::vec4& f : engine::readBufferAs<glm::vec4>(context, hybridRig.player().field()->buffers().forces))
        strongest = std::max(strongest, glm::length(glm::vec3(f)));
      EXPECT_GE(strongest, 300.0f);
    }
    const auto path = pureRig.controlPoints();
    const auto played = hybridRig.controlPoints();
    for (std::uint32_t t = 0; t < hybrid.layout.wispCount(); ++t) {
      const std::uint32_t first = hybrid.layout.wisps[t].firstControlPoint;
      for (std::uint32_t j = 0; j < hybrid.layout.wisps[t].controlPointCount; ++j) {
        const glm::vec3 p(played[first + j].position);
        EXPECT_TRUE(std::isfinite(p.x + p.y + p.z)) << "frame " << frame;
        const float offPath = glm::distance(p, glm::vec3(path[first + j].position));
        if (j == 0) {
          EXPECT_LE(offPath, 1e-6f) << "the root stays on the key-frame path, frame " << frame << " track " << t;
          continue;
        }
        // Masses end outside the head (margin, less the distance grid's interpolation error).
        EXPECT_GE(builtinHead().signedDistance(p), hybridScene.physics.collisionMargin - 1.5e-3f) << "frame " << frame;
        largest = std::max(largest, offPath);
        sum += offPath;
        ++count;
      }
    }
  }
  return {largest, static_cast<float>(sum / static_cast<double>(count))};
}

TEST_F(KeyFramePlayback, HybridFollowsTheKeysWhileGravityWindAndHeadAct) {
  const OffPath gentle = hybridOffPath(context(), 0.25f, false);
  const OffPath half = hybridOffPath(context(), 0.5f, false);
  const OffPath windy = hybridOffPath(context(), 0.5f, true);
  const OffPath full = hybridOffPath(context(), 1.0f, true);
  std::printf("hybrid off the key-frame path, mean (largest): weight 0.25 %.2f (%.1f) mm, 0.5 %.2f (%.1f) mm, "
              "0.5 + wind %.2f (%.1f) mm, 1 + wind %.2f (%.1f) mm\n",
              1e3f * gentle.mean, 1e3f * gentle.largest, 1e3f * half.mean, 1e3f * half.largest, 1e3f * windy.mean,
              1e3f * windy.largest, 1e3f * full.mean, 1e3f * full.largest);
  EXPECT_GT(gentle.mean, 1e-5f);        // physics acts
  EXPECT_GT(half.mean, gentle.mean);    // more with a larger weight
  EXPECT_GT(windy.mean, half.mean);     // and the wind adds to gravity
  EXPECT_GT(full.mean, windy.mean);
  EXPECT_LT(full.largest, 0.15f);       // still drawn to the keys: within 15 cm of them
}

// Key frames, and the hybrid with its physics, played in batches (past the storage-binding limit):
// every render point of every frame bit for bit as the whole hairstyle's.
TEST_F(KeyFramePlayback, SplitHairPlaysBitForBitAsWhole) {
  for (const float weight : {0.0f, 0.5f}) {
    compute::Scene scene = makeKeyFrameScene();
    scene.keyFrames.physicsWeight = weight;
    const auto play = [&](std::uint64_t maxBindingBytes, std::size_t& batches) {
      compute::PreparedScene prepared = compute::prepareScene(scene, "key-frame batches test");
      compute::HeadDistanceBuffers head(context(), *prepared.distance);
      const compute::Frame frame(context(), prepared, scene, compute::Frame::Motion::KeyFrames, head,
                                 scene.physics.collisionMargin, maxBindingBytes);
      batches = frame.batches().size();
      std::vector<glm::vec4> points;
      for (std::uint64_t f = 0; f < 14; ++f) { // key 0, its in-betweens, key 1, on toward key 2
        context().submitAndWait([&](VkCommandBuffer cmd) { frame.record(cmd, nullptr, f); });
        for (const compute::Frame::Batch& b : frame.batches()) {
          const auto part = b.formation->buffers().readRenderPoints(context());
          points.insert(points.end(), part.begin(), part.end());
        }
      }
      return points;
    };
    std::size_t wholeBatches = 0, splitBatches = 0;
    const auto whole = play(0, wholeBatches);
    // A limit a third of one frame's render points forces at least three batches.
    const auto split = play(whole.size() / 14 * sizeof(glm::vec4) / 3, splitBatches);
    EXPECT_EQ(wholeBatches, 1u);
    EXPECT_GE(splitBatches, 3u) << "physicsWeight " << weight;
    ASSERT_EQ(split.size(), whole.size());
    for (std::size_t i = 0; i < whole.size(); ++i)
      ASSERT_EQ(std::memcmp(&split[i], &whole[i], sizeof(glm::vec4)), 0)
          << "physicsWeight " << weight << ", render point " << i % (whole.size() / 14) << " of frame "
          << i / (whole.size() / 14);
  }
}

// A key that doubles wisp 0's strands and halves its closeness (and gives it fuzziness, another
// seed, jitter and root width): at that key's frame every strand of the hair — wisp 0's new ones
// included, on the tighter spiral — is where, and as wide as, the key alone formed at rest puts it;
// at key 0 the new strands lie collapsed on their roots; in between they grow steadily and no
// skeleton node moves more than twice its linear step.
TEST_F(KeyFramePlayback, AKeyChangesAWispsStrandCountAndCloseness) {
  compute::Scene scene = makePhysicsScene(builtinHead());
  scene.physics.enabled = false;
  const std::uint32_t strands = scene.wisps[0].strandCount;
  compute::KeyFrameDesc key1;
  key1.inbetweens = 9;
  compute::WispDesc denser = scene.wisps[0];
  denser.strandCount = 2 * strands;
  denser.seed = 99;              // other fuzziness and width streams
  denser.thicknessJitter = 0.4f;
  denser.thicknessRoot *= 1.5f;
  for (compute::CapturedPoint& p : denser.controlPoints) {
    p.closeness *= 0.5f;
    p.fuzziness = 0.6f;            // fuzzier: key 0's wisp has none
  }
  key1.replace.push_back({0, denser});
  scene.keyFrames.keys = {key1};
  scene.keyFrames.dragNoise = 0.0f;

  compute::PreparedScene prepared = compute::prepareScene(scene, "key-frame test");
  const compute::KeyFrameTimeline& timeline = *prepared.keyFrames;
  ASSERT_EQ(timeline.trackCount(), scene.wisps.size());
  ASSERT_EQ(prepared.layout.wisps[0].strandCount, 2 * strands) << "the track holds the most strands a key draws";

  // Key 1 on its own, at rest.
  compute::Scene alone = scene;
  alone.keyFrames.keys.clear();
  alone.wisps[0] = denser;
  compute::PreparedScene restPrepared = compute::prepareScene(alone, "key 1 alone");
  compute::HeadDistanceBuffers restHead(context(), *restPrepared.distance);
  const compute::Frame rest(context(), restPrepared, alone, compute::Frame::Motion::Rest, restHead,
                            alone.physics.collisionMargin);
  context().submitAndWait([&](VkCommandBuffer cmd) { rest.record(cmd, nullptr, 0); });
  const auto& restBuffers = rest.batches().front().formation->buffers();
  const auto expected = engine::readBufferAs<glm::vec4>(context(), restBuffers.strandPoints);
  const auto expectedRoots = engine::readBufferAs<gpu::StrandRootGpu>(context(), restBuffers.roots);
  ASSERT_EQ(restPrepared.layout.strandPointCount, prepared.layout.strandPointCount);

  KeyFrameRig rig(context(), prepared, scene);
  const compute::HairLayout& layout = prepared.layout;
  const auto strandPoints = [&] { return engine::readBufferAs<glm::vec4>(context(), rig.formation().buffers().strandPoints); };
  std::vector<float> grown(strands, 0.0f);
  std::vector<gpu::ControlPointGpu> previous;
  for (std::uint64_t frame = 0; frame < timeline.frameCount(); ++frame) {
    rig.play(frame);
    const auto points = strandPoints();
    for (std::uint32_t i = strands; i < 2 * strands; ++i) { // wisp 0's new strands
      const gpu::StrandGpu& st = layout.strands[layout.wisps[0].firstStrand + i];
      float length = 0.0f;
      for (std::uint32_t j = 1; j < st.pointCount; ++j)
        length += glm::distance(glm::vec3(points[st.firstPoint + j]), glm::vec3(points[st.firstPoint + j - 1]));
      if (frame == 0) {
        EXPECT_EQ(length, 0.0f) << "strand " << i << " at key 0";
      }
      EXPECT_GE(length, 0.98f * grown[i - strands]) << "strand " << i << " shrank at frame " << frame;
      grown[i - strands] = length;
    }
    const auto now = rig.controlPoints();
    if (!previous.empty()) {
      const float steps = static_cast<float>(timeline.keyStarts[1]);
      for (std::uint32_t t = 0; t < timeline.trackCount(); ++t) {
        const auto a = timeline.nodes(0, t);
        const auto b = timeline.nodes(1, t);
        const std::uint32_t first = layout.wisps[t].firstControlPoint;
        for (std::size_t j = 0; j < a.size(); ++j) {
          const float linear = glm::distance(glm::vec3(a[j].position), glm::vec3(b[j].position)) / steps;
          EXPECT_LE(glm::distance(glm::vec3(now[first + j].position), glm::vec3(previous[first + j].position)),
                    2.0f * linear + 1e-6f)
              << "frame " << frame << " track " << t << " node " << j;
        }
      }
    }
    previous = now;
  }
  // At key 1's frame (the last): every strand as key 1 alone forms it.
  const auto played = strandPoints();
  const auto roots = engine::readBufferAs<gpu::StrandRootGpu>(context(), rig.formation().buffers().roots);
  for (std::size_t i = 0; i < layout.strands.size(); ++i)
    ASSERT_LE(glm::distance(glm::vec3(roots[i].position), glm::vec3(expectedRoots[i].position)), 1e-6f) << "root " << i;
  for (std::size_t i = 0; i < layout.strandPointCount; ++i) {
    ASSERT_LE(glm::distance(glm::vec3(played[i]), glm::vec3(expected[i])), 1e-5f) << "strand point " << i;
    ASSERT_NEAR(played[i].w, expected[i].w, 1e-7f) << "width of strand point " << i;
  }
  // The halved closeness draws the tighter spiral: the last imitator's root is nearer the skeleton's.
  const glm::vec2 skeletonUV = roots[layout.wisps[0].firstStrand].uv;
  const float outer = glm::distance(roots[layout.wisps[0].firstStrand + strands - 1].uv, skeletonUV);
  rig.play(0);
  const auto keyZeroRoots = engine::readBufferAs<gpu::StrandRootGpu>(context(), rig.formation().buffers().roots);
  EXPECT_NEAR(outer, 0.5f * glm::distance(keyZeroRoots[layout.wisps[0].firstStrand + strands - 1].uv,
                                          keyZeroRoots[layout.wisps[0].firstStrand].uv), 1e-5f);
  for (float g : grown) EXPECT_GT(g, 0.05f) << "every new strand has grown to its length";
}

// A wisp from the crown down the left side of the head at key 0 and down the right side at key 1:
// the straight path between the two runs through the middle of the head. Every skeleton node of
// every in-between stays at or outside the physics margin, and both keys still play back exactly.
TEST_F(KeyFramePlayback, InBetweensStayOutsideTheHead) {
  const compute::Head& head = builtinHead();
  compute::Scene scene = makePhysicsScene(head);
  scene.physics.enabled = false;
  const float margin = scene.physics.collisionMargin;
  const compute::ScalpPatch patch = compute::ScalpPatch::fit(head);
  const glm::vec3 center = head.skull().center;
  const float radius = head.skull().radius;
  const glm::vec2 rootUV = patch.closestUV(center + glm::vec3(0.0f, 2.0f * radius, 0.0f));
  const auto sideWisp = [&](float side) {
    compute::WispDesc wisp;
    wisp.rootUV = rootUV;
    wisp.strandCount = 8;
    wisp.seed = 5;
    wisp.controlPoints.push_back({patch.position(rootUV), 0.0008f, 0.0f});
    for (int j = 1; j <= 20; ++j) {
      const float s = 1.6f * static_cast<float>(j) / 20.0f; // from the crown down to below the ear
      const glm::vec3 p = center + (radius + 0.015f) * glm::vec3(side * std::sin(s), std::cos(s), 0.0f);
      wisp.controlPoints.push_back({head.pushOutside(p, margin + 0.003f), 0.0008f, 0.0f});
    }
    return wisp;
  };
  scene.wisps = {sideWisp(-1.0f)};
  compute::KeyFrameDesc right;
  right.inbetweens = 11;
  right.wisps = {sideWisp(1.0f)};
  scene.keyFrames.keys = {right};
  scene.keyFrames.dragNoise = 0.0f;

  compute::PreparedScene prepared = compute::prepareScene(scene, "key-frame test");
  const compute::KeyFrameTimeline& timeline = *prepared.keyFrames;
  ASSERT_EQ(timeline.trackCount(), 1u);
  const compute::HeadDistanceField& field = *prepared.distance;
  const auto a = timeline.nodes(0, 0);
  const auto b = timeline.nodes(1, 0);
  float straightDeepest = 0.0f;
  for (std::size_t j = 1; j < a.size(); ++j)
    straightDeepest = std::min(straightDeepest, field.distance(0.5f * glm::vec3(a[j].position + b[j].position)));
  ASSERT_LT(straightDeepest, -0.02f) << "the straight path must cross the head";

  KeyFrameRig rig(context(), prepared, scene);
  float closest = 1.0f;
  for (std::uint64_t frame = 0; frame < timeline.frameCount(); ++frame) {
    rig.play(frame);
    const auto played = rig.controlPoints();
    for (std::size_t j = 1; j < a.size(); ++j) {
      const float d = field.distance(glm::vec3(played[j].position));
      closest = std::min(closest, d);
      EXPECT_GE(d, margin - 1e-4f) << "frame " << frame << " node " << j;
    }
    for (std::uint32_t key = 0; key < 2; ++key) {
      if (frame != timeline.keyStarts[key]) continue;
      const auto nodes = timeline.nodes(key, 0);
      for (std::size_t j = 0; j < nodes.size(); ++j)
        EXPECT_LE(glm::length(glm::vec3(played[j].position - nodes[j].position)), 1e-6f) << "key " << key << " node " << j;
    }
  }
  std::printf("[ measured ] a key pair through the head: the straight path reaches %.3g m inside, the played "
              "nodes stay %.3g m out (margin %.3g m)\n",
              static_cast<double>(-straightDeepest), static_cast<double>(closest), static_cast<double>(margin));
}

} // namespace
} // namespace hs::test
