// The key-frame timeline on the host: keys resolved from a scene's edits, tracks followed over the
// keys (growing and shrinking wisps included), resampled key nodes, the direction check's masks,
// where each frame falls, and bad timelines refused with the key named.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "KeyFrameTimeline.h"
#include "MassSampling.h"
#include "Scene.h"
#include "SceneFile.h"
#include "SceneJson.h"

namespace hs::compute {
namespace {

// A straight wisp at root (u,v) going along `direction` with `points` points 1 cm apart.
KeyedWisp straightWisp(glm::vec2 uv, glm::vec3 direction, std::uint32_t points, std::uint32_t strands = 5) {
  KeyedWisp w;
  w.wisp.rootUV = uv;
  const glm::vec3 root(uv.x, 0.1f, uv.y);
  for (std::uint32_t j = 0; j < points; ++j)
    w.wisp.points.push_back({root + 0.01f * static_cast<float>(j) * direction, 0.001f + 0.0001f * static_cast<float>(j), 0.2f});
  w.style.strandCount = strands;
  return w;
}

TEST(KeyFrameTimeline, FollowsWispsAsTracksWithGrowingAndShrinkingOnes) {
  // Key 1 stores its wisps in another order, drops the wisp at (0.8, 0.5) and adds one at (0.5, 0.9).
  const std::vector<std::vector<KeyedWisp>> keys{
      {straightWisp({0.2f, 0.5f}, {0, -1, 0}, 6), straightWisp({0.8f, 0.5f}, {0, -1, 0}, 4),
       straightWisp({0.5f, 0.2f}, {0, -1, 0}, 5)},
      {straightWisp({0.5f, 0.9f}, {0, -1, 0}, 3), straightWisp({0.52f, 0.21f}, {1, -1, 0}, 8),
       straightWisp({0.21f, 0.5f}, {-1, -1, 0}, 12)}};
  const std::vector<std::uint32_t> inbetweens{9};
  const KeyFrameSetup setup = buildKeyFrameTimeline(keys, inbetweens, 0.003f, 4u, 0.15f, FormationSettings{});
  const KeyFrameTimeline& t = setup.timeline;
  ASSERT_EQ(t.trackCount(), 4u);
  // Tracks in order: key 0's wisps, then the wisp new in key 1.
  EXPECT_EQ(t.tracks[0].wisps, (std::vector<std::uint32_t>{0, 2}));
  EXPECT_EQ(t.tracks[0].nodeCount, 12u); // 6 -> 12, the paper's example
  EXPECT_EQ(t.tracks[1].lastKey, 0u);    // shrinks into its root
  EXPECT_EQ(t.tracks[2].wisps, (std::vector<std::uint32_t>{2, 1}));
  EXPECT_EQ(t.tracks[3].firstKey, 1u);   // grows out of its root
  EXPECT_EQ(setup.layout.wispCount(), 4u);
  EXPECT_EQ(t.nodesPerKey, 12u + 4u + 8u + 3u);

  // Track 0 at key 0: the 6 sketched nodes resampled as Fig. 8 says (2,1,1,1,1 new nodes).
  const auto resampled = resampleWisp(keys[0][0].wisp.points, 12);
  const auto nodes0 = t.nodes(0, 0);
  ASSERT_EQ(nodes0.size(), 12u);
  for (std::size_t j = 0; j < 12; ++j) {
    EXPECT_EQ(glm::vec3(nodes0[j].position), resampled[j].position);
    EXPECT_FLOAT_EQ(nodes0[j].position.w, static_cast<float>(j) / 11.0f);
  }
  // The shrinking wisp is collapsed at its root in key 1; the growing one in key 0, with the root's
  // closeness and no fuzziness (its strands are points on the scalp).
  for (const auto& n : t.nodes(1, 1)) EXPECT_EQ(glm::vec3(n.position), keys[0][1].wisp.points[0].position);
  for (const auto& n : t.nodes(0, 3)) {
    EXPECT_EQ(glm::vec3(n.position), keys[1][0].wisp.points[0].position);
    EXPECT_EQ(n.closeness, keys[1][0].wisp.points[0].closeness);
    EXPECT_EQ(n.fuzziness, 0.0f);
  }
  // The rest wisps (what the hair shows before playing) are key 0.
  EXPECT_EQ(setup.restWisps[3].points.front().position, setup.restWisps[3].points.back().position);
  EXPECT_EQ(setup.restWisps[0].rootUV, keys[0][0].wisp.rootUV);
  // Roots travel in (u,v) from key to key.
  EXPECT_EQ(t.transitions[0].rootUV, glm::vec4(0.2f, 0.5f, 0.21f, 0.5f));
  EXPECT_EQ(t.transitions[3].rootUV, glm::vec4(0.5f, 0.9f, 0.5f, 0.9f));
  // Two keys: both are ends of the timeline, eased on every axis.
  for (const auto& k : t.transitions) {
    EXPECT_EQ(k.easeStartMask, 7u);
    EXPECT_EQ(k.easeEndMask, 7u);
    EXPECT_EQ(k.seed, 4u);
    EXPECT_FLOAT_EQ(k.noiseAmplitude, 0.003f);
  }
}

// A wisp's strand count, widths, seed and jitter change from key to key: the track holds the most
// strands any of its keys draws, and each transition carries both keys' values; a wisp that is
// collapsed outside its keys keeps its nearest key's.
TEST(KeyFrameTimeline, CarriesEveryKeysStrandCountAndWidths) {
  KeyedWisp a = straightWisp({0.3f, 0.5f}, {0, -1, 0}, 5, 6);
  KeyedWisp b = straightWisp({0.3f, 0.5f}, {0, -1, 0}, 5, 13);
  b.style.thicknessRoot = 0.002f;
  b.style.thicknessTip = 0.0001f;
  b.style.seed = 77;
  b.style.thicknessJitter = 0.5f;
  KeyedWisp c = straightWisp({0.3f, 0.5f}, {0, -1, 0}, 5, 4);
  const KeyedWisp added = straightWisp({0.7f, 0.5f}, {0, -1, 0}, 4, 9);
  const std::vector<std::vector<KeyedWisp>> keys{{a}, {b, added}, {c, added}};
  const std::vector<std::uint32_t> inbetweens{4, 4};
  const KeyFrameSetup setup = buildKeyFrameTimeline(keys, inbetweens, 0.0f, 1u, 0.15f, FormationSettings{});
  const KeyFrameTimeline& t = setup.timeline;
  ASSERT_EQ(t.trackCount(), 2u);
  EXPECT_EQ(setup.layout.wisps[0].strandCount, 13u);
  EXPECT_EQ(setup.layout.wisps[1].strandCount, 9u);
  const gpu::KeyTransitionGpu& first = t.transitions[0];  // track 0, key 0 -> 1
  const gpu::KeyTransitionGpu& second = t.transitions[2]; // track 0, key 1 -> 2
  EXPECT_EQ(first.strandsA, 6u);
  EXPECT_EQ(first.strandsB, 13u);
  EXPECT_EQ(second.strandsA, 13u);
  EXPECT_EQ(second.strandsB, 4u);
  EXPECT_EQ(first.thickness, glm::vec4(a.style.thicknessRoot, a.style.thicknessTip, 0.002f, 0.0001f));
  EXPECT_EQ(second.thickness, glm::vec4(0.002f, 0.0001f, c.style.thicknessRoot, c.style.thicknessTip));
  EXPECT_EQ(first.seedA, a.style.seed);
  EXPECT_EQ(first.seedB, 77u);
  EXPECT_EQ(second.seedA, 77u);
  EXPECT_EQ(first.jitterA, a.style.thicknessJitter);
  EXPECT_EQ(first.jitterB, 0.5f);
  EXPECT_EQ(second.jitterB, c.style.thicknessJitter);
  // The wisp added at key 1 is collapsed at key 0 with its own count: no strand grows on its own.
  EXPECT_EQ(t.transitions[1].strandsA, 9u);
  EXPECT_EQ(t.transitions[1].strandsB, 9u);
}

TEST(KeyFrameTimeline, EasesAnAxisOnlyWhereTheMotionReversesAtTheKey) {
  // One wisp swings +x then back -x while it keeps falling in y: at key 1 x reverses, y does not.
  auto at = [](float x, float y) {
    KeyedWisp w = straightWisp({0.5f, 0.5f}, {0, -1, 0}, 5);
    for (std::size_t j = 1; j < w.wisp.points.size(); ++j) w.wisp.points[j].position += glm::vec3(x, y, 0.0f) * float(j);
    return std::vector<KeyedWisp>{w};
  };
  const std::vector<std::vector<KeyedWisp>> keys{at(0, 0), at(0.01f, -0.002f), at(-0.01f, -0.004f)};
  const std::vector<std::uint32_t> inbetweens{5, 5};
  const KeyFrameTimeline t = buildKeyFrameTimeline(keys, inbetweens, 0.0f, 1u, 0.15f, FormationSettings{}).timeline;
  ASSERT_EQ(t.transitions.size(), 2u);
  EXPECT_EQ(t.transitions[0].easeStartMask, 7u); // the first key: from rest
  EXPECT_EQ(t.transitions[0].easeEndMask, 1u);   // x reverses at key 1; y and z do not
  EXPECT_EQ(t.transitions[1].easeStartMask, 1u);
  EXPECT_EQ(t.transitions[1].easeEndMask, 7u);   // the last key: to rest
}

TEST(KeyFrameTimeline, PlacesEveryFrameOnItsTransition) {
  const std::vector<std::vector<KeyedWisp>> keys{{straightWisp({0.5f, 0.5f}, {0, -1, 0}, 3)},
                                                 {straightWisp({0.5f, 0.5f}, {1, -1, 0}, 3)},
                                                 {straightWisp({0.5f, 0.5f}, {0, -1, 1}, 3)}};
  const std::vector<std::uint32_t> inbetweens{3, 1};
  const KeyFrameTimeline t = buildKeyFrameTimeline(keys, inbetweens, 0.0f, 1u, 0.15f, FormationSettings{}).timeline;
  EXPECT_EQ(t.keyStarts, (std::vector<std::uint64_t>{0, 4, 6}));
  EXPECT_EQ(t.frameCount(), 7u);
  const auto check = [&](std::uint64_t frame, std::uint32_t transition, float tt) {
    const KeyFrameTimeline::Position p = t.at(frame);
    EXPECT_EQ(p.transition, transition) << "frame " << frame;
    EXPECT_FLOAT_EQ(p.t, tt) << "frame " << frame;
  };
  check(0, 0, 0.0f);
  check(1, 0, 0.25f);
  check(3, 0, 0.75f);
  check(4, 1, 0.0f); // key 1 is t = 0 of the transition leaving it
  check(5, 1, 0.5f);
  check(6, 1, 1.0f); // the last key
  check(1000, 1, 1.0f);
}

TEST(KeyFrameTimeline, RefusesEmptyKeysAndZeroInbetweens) {
  const std::vector<std::vector<KeyedWisp>> empty{{straightWisp({0.5f, 0.5f}, {0, -1, 0}, 3)}, {}};
  const std::vector<std::uint32_t> one{1};
  EXPECT_THROW(buildKeyFrameTimeline(empty, one, 0.0f, 1u, 0.15f, FormationSettings{}), std::invalid_argument);
  const std::vector<std::vector<KeyedWisp>> keys{{straightWisp({0.5f, 0.5f}, {0, -1, 0}, 3)},
                                                 {straightWisp({0.5f, 0.5f}, {0, -1, 0}, 3)}};
  const std::vector<std::uint32_t> zero{0};
  EXPECT_THROW(buildKeyFrameTimeline(keys, zero, 0.0f, 1u, 0.15f, FormationSettings{}), std::invalid_argument);
}

// ------------------------------------------------------------------------------------------------
// The scene file's key frames

std::string sceneWithKeys(const std::string& keyFrames) {
  const std::string wisp = R"({"strands": 3, "rootUV": [0.5, 0.5], "controlPoints": [)"
                           R"({"position": [0, 0.1, 0]}, {"position": [0, 0.05, 0.01]}]})";
  return R"({"format": "hairsketch-scene", "version": 1, "wisps": [)" + wisp + ", " + wisp + ", " + wisp +
         R"(], "keyFrames": )" + keyFrames + "}";
}

TEST(KeyFrameScene, ResolvesEditsAgainstThePreviousKey) {
  const Scene scene = parseScene(sceneWithKeys(R"({"dragNoise": 0.002, "keys": [
      {"inbetweens": 12, "replace": [{"wisp": 1, "with": {"strands": 7, "controlPoints": [
          {"position": [0, 0.1, 0]}, {"position": [0.02, 0.04, 0]}, {"position": [0.03, 0.0, 0]}]}}],
       "remove": [0], "add": [{"strands": 9, "rootUV": [0.2, 0.3], "controlPoints": [
          {"position": [0, 0.1, 0]}, {"position": [0, 0.0, 0]}]}]},
      {"inbetweens": 3, "wisps": [{"strands": 2, "controlPoints": [{"position": [0, 0.1, 0]}, {"position": [0, 0, 0.1]}]}]}
    ]})"),
                                 "keys.json");
  ASSERT_EQ(scene.keyFrames.keys.size(), 2u);
  EXPECT_FLOAT_EQ(scene.keyFrames.dragNoise, 0.002f);
  const auto keys = resolveKeyFrames(scene, "keys.json");
  ASSERT_EQ(keys.size(), 3u);
  ASSERT_EQ(keys[1].size(), 3u); // wisp 0 removed, wisp 1 re-sketched (now first), one added
  EXPECT_EQ(keys[1][0].strandCount, 7u);
  EXPECT_EQ(keys[1][1].strandCount, 3u);
  EXPECT_EQ(keys[1][2].strandCount, 9u);
  ASSERT_EQ(keys[2].size(), 1u);
  EXPECT_EQ(keyFrameStarts(scene.keyFrames), (std::vector<std::uint64_t>{0, 13, 17}));
  // Saved and read back, the timeline is the same file.
  const std::string text = sceneToJson(scene);
  EXPECT_EQ(sceneToJson(parseScene(text, "again.json")), text);
}

void expectRefused(const std::string& keyFrames, const std::string& message) {
  try {
    parseScene(sceneWithKeys(keyFrames), "bad.json");
    ADD_FAILURE() << "accepted: " << keyFrames;
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
  }
}

TEST(KeyFrameScene, RefusesBadTimelinesNamingTheKey) {
  expectRefused(R"({"keys": [{"inbetweens": 0}]})", "bad.json: keyFrames.keys[0].inbetweens: expected an integer in [1,10000], got 0");
  expectRefused(R"({"keys": [{"inbetweens": 10000000}]})", "keyFrames.keys[0].inbetweens: expected an integer in [1,10000], got 10000000");
  expectRefused(R"({"keys": [{"remove": [0, 1, 2]}]})", "keyFrames.keys[0] (key 1): the key has no wisps");
  expectRefused(R"({"keys": [{"wisps": []}]})", "keyFrames.keys[0] (key 1): the key has no wisps");
  expectRefused(R"({"keys": [{}, {"remove": [5]}]})",
                "keyFrames.keys[1] (key 2).remove[0]: expected the index of a wisp of key 1 (0 to 2), got 5");
  expectRefused(R"({"keys": [{"replace": [{"wisp": 3, "with": {"controlPoints": [{"position": [0,0.1,0]}, {"position": [0,0,0]}]}}]}]})",
                "keyFrames.keys[0] (key 1).replace[0].wisp: expected the index of a wisp of key 0 (0 to 2), got 3");
  expectRefused(R"({"keys": [{"remove": [1, 1]}]})", "wisp 1 is edited twice");
  expectRefused(R"({"keys": [{"wisps": [], "add": []}]})", "either \"wisps\"");
  expectRefused(R"({"physicsWeight": 2, "keys": [{}]})", "keyFrames.physicsWeight: expected a number in [0,1]");
  expectRefused(R"({"keys": 3})", "keyFrames.keys: expected an array of key frames");
  std::string longest = R"({"keys": [)";
  for (int k = 0; k < 101; ++k) longest += std::string(k ? ", " : "") + R"({"inbetweens": 10000})";
  expectRefused(longest + "]}", "keyFrames.keys: expected at most 1000000 frames on the timeline, got 1010101");
}

} // namespace
} // namespace hs::compute
