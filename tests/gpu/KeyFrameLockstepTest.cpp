// Lockstep tests of the key-frame kernels against reference/KeyFrameReference.cpp:
// keyframe_interpolate.comp over seeded tracks (an odd count, so the bounds guard runs; varied node
// counts, one-node tracks included; every per-axis ease combination; roots that move on the scalp
// and roots that stay), with the property that every key plays back as sketched; and
// keyframe_hybrid.comp, which also writes the hybrid's rest state from the key-frame path.
#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <sstream>
#include <vector>

#include <gtest/gtest.h>

#include "Buffer.h"
#include "FormationFixtures.h"
#include "GpuTest.h"
#include "KeyFrameInterpolatePass.h"
#include "KeyFramePlayer.h"
#include "DynamicsBuffers.h"
#include "HairBuffers.h"
#include "Head.h"
#include "HeadDistanceBuffers.h"
#include "HeadDistanceField.h"
#include "KeyFrameEasing.h"
#include "PhysicsModel.h"
#include "keyframe_shared.h"
#include "KeyFrameReference.h"

namespace hs::test {
namespace {

namespace reference = compute::reference;

constexpr std::uint32_t kKeys = 3;

struct KeyCase {
  std::uint32_t trackCount = 0;
  std::uint32_t nodesPerKey = 0;
  std::vector<gpu::KeyTransitionGpu> transitions; // (kKeys - 1) * trackCount
  std::vector<gpu::ControlPointGpu> keyNodes;     // kKeys * nodesPerKey
  std::vector<gpu::WispGpu> wisps;                // trackCount, rootUV overwritten by the kernel
};

// `count` tracks with 1..40 nodes over kKeys keys; start and end masks run through all 8 values, so
// every axis sees every (easeStart, easeEnd) pair; every third track keeps its root (u,v).
KeyCase makeKeyCase(const compute::ScalpPatch& patch, std::uint32_t count, std::uint32_t seed) {
  KeyCase c;
  c.trackCount = count;
  SeededRandom random{seed};
  std::vector<std::uint32_t> firstNode, nodeCount;
  for (std::uint32_t w = 0; w < count; ++w) {
    firstNode.push_back(c.nodesPerKey);
    nodeCount.push_back(w % 9 == 4 ? 1u : 2u + (w * 7u) % 39u);
    c.nodesPerKey += nodeCount.back();
  }
  c.keyNodes.resize(std::size_t{kKeys} * c.nodesPerKey);
  std::vector<glm::vec2> roots(std::size_t{kKeys} * count);
  for (std::uint32_t k = 0; k < kKeys; ++k)
    for (std::uint32_t w = 0; w < count; ++w) {
      const glm::vec2 base{0.2f + 0.6f * static_cast<float>(w) / static_cast<float>(count), 0.3f};
      const bool rootMoves = w % 3 != 0;
      const glm::vec2 uv = base + (rootMoves ? 0.1f * glm::vec2(random.next(), random.next()) : glm::vec2(0.0f));
      roots[std::size_t{k} * count + w] = uv;
      const glm::vec3 root = patch.position(uv);
      for (std::uint32_t j = 0; j < nodeCount[w]; ++j) {
        const float along = nodeCount[w] == 1 ? 0.0f : static_cast<float>(j) / static_cast<float>(nodeCount[w] - 1);
        gpu::ControlPointGpu& n = c.keyNodes[std::size_t{k} * c.nodesPerKey + firstNode[w] + j];
        const glm::vec3 p = root + 0.3f * along * glm::vec3(random.next() - 0.5f, -1.0f, random.next() - 0.5f);
        n.position = glm::vec4(p, along);
        n.closeness = 0.0005f + 0.001f * random.next();
        n.fuzziness = random.next();
      }
    }
  for (std::uint32_t k = 0; k + 1 < kKeys; ++k)
    for (std::uint32_t w = 0; w < count; ++w) {
      gpu::KeyTransitionGpu t{};
      t.firstNode = firstNode[w];
      t.nodeCount = nodeCount[w];
      t.easeStartMask = (w + k) % 8u;
      t.easeEndMask = (7u - w % 8u + w / 8u + k) % 8u;
      t.seed = 1000u + 17u * w;
      t.noiseAmplitude = 0.005f + 0.02f * random.next();
      t.rootUV = glm::vec4(roots[std::size_t{k} * count + w], roots[std::size_t{k + 1} * count + w]);
      // Strand counts that stay, grow and shrink; widths that change.
      t.strandsA = 1u + (w * 5u + 3u * k) % 7u;
      t.strandsB = 1u + (w * 5u + 3u * (k + 1u)) % 7u;
      t.thickness = glm::vec4(0.001f + 0.001f * random.next(), 0.0003f + 0.0003f * random.next(),
                              0.001f + 0.001f * random.next(), 0.0003f + 0.0003f * random.next());
      t.seedA = 40u + w + k;
      t.seedB = w % 2 == 0 ? t.seedA : 40u + w + k + 1u;
      t.jitterA = 0.25f * random.next();
      t.jitterB = 0.25f * random.next();
      c.transitions.push_back(t);
    }
  c.wisps.resize(count);
  for (std::uint32_t w = 0; w < count; ++w) {
    c.wisps[w].firstControlPoint = firstNode[w];
    c.wisps[w].controlPointCount = nodeCount[w];
    c.wisps[w].rootUV = glm::vec2(-3.0f);
  }
  return c;
}

class KeyFrameLockstep : public GpuTest {
protected:
  struct Gpu {
    engine::Buffer patch;
    engine::Buffer transitions;
    engine::Buffer keyNodes;
    engine::Buffer controlPoints;
    engine::Buffer wisps;
  };

  Gpu upload(const compute::ScalpPatch& scalp, const KeyCase& c) {
    const gpu::ScalpPatchGpu patchData = scalp.toGpu();
    gpu::ControlPointGpu sentinel{};
    sentinel.position = glm::vec4(-7.0f);
    sentinel.closeness = -7.0f;
    return {engine::createDeviceBuffer(context(), &patchData, sizeof(patchData), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                       "scalp patch"),
            engine::createStorageBuffer(context(), c.transitions, "key transitions"),
            engine::createStorageBuffer(context(), c.keyNodes, "key nodes"),
            engine::createStorageBuffer(context(), std::vector<gpu::ControlPointGpu>(c.nodesPerKey, sentinel),
                                        "control points"),
            engine::createStorageBuffer(context(), c.wisps, "wisps")};
  }

  compute::KeyFrameInterpolatePass makePass(const Gpu& g, const KeyCase& c) {
    return compute::KeyFrameInterpolatePass(
        context(), compute::KeyFrameBuffers{&g.patch, &g.transitions, &g.keyNodes, &g.controlPoints, &g.wisps},
        c.trackCount, kKeys - 1, c.nodesPerKey);
  }

  struct Result {
    std::vector<gpu::ControlPointGpu> controlPoints;
    std::vector<gpu::WispGpu> wisps;
  };

  Result runGpu(const compute::KeyFrameInterpolatePass& pass, const Gpu& g, std::uint32_t transition, float t,
                float seconds) {
    context().submitAndWait([&](VkCommandBuffer cmd) { pass.record(cmd, transition, t, seconds); });
    return {engine::readBufferAs<gpu::ControlPointGpu>(context(), g.controlPoints),
            engine::readBufferAs<gpu::WispGpu>(context(), g.wisps)};
  }

  static Result runCpu(const compute::ScalpPatch& patch, const KeyCase& c, std::uint32_t transition, float t,
                       float seconds) {
    Result r;
    gpu::ControlPointGpu sentinel{};
    sentinel.position = glm::vec4(-7.0f);
    sentinel.closeness = -7.0f;
    r.controlPoints.assign(c.nodesPerKey, sentinel);
    r.wisps = c.wisps;
    reference::interpolateKeyFrames(patch, c.transitions, c.keyNodes, c.trackCount, transition, c.nodesPerKey, t,
                                    seconds, r.controlPoints, r.wisps);
    return r;
  }
};

constexpr std::array<float, 5> kFractions{0.0f, 0.13f, 0.5f, 0.87f, 1.0f};

TEST_F(KeyFrameLockstep, CaseCoversEveryEaseCombination) {
  const KeyCase c = makeKeyCase(capPatch(), 37, 11u);
  for (std::uint32_t axis = 0; axis < 3; ++axis) {
    std::array<bool, 4> seen{};
    for (const auto& k : c.transitions)
      seen[((k.easeStartMask >> axis) & 1u) * 2u + ((k.easeEndMask >> axis) & 1u)] = true;
    for (std::size_t combo = 0; combo < 4; ++combo) EXPECT_TRUE(seen[combo]) << "axis " << axis << " combo " << combo;
  }
}

TEST_F(KeyFrameLockstep, InBetweensMatchTheReference) {
  const compute::ScalpPatch patch = capPatch();
  const KeyCase c = makeKeyCase(patch, 37, 11u); // 37: not a multiple of the workgroup size
  const Gpu g = upload(patch, c);
  const compute::KeyFrameInterpolatePass pass = makePass(g, c);
  for (std::uint32_t transition = 0; transition + 1 < kKeys; ++transition)
    for (float t : kFractions) {
      const float seconds = 3.7f + 2.0f * t + static_cast<float>(transition);
      const Result expected = runCpu(patch, c, transition, t, seconds);
      const Result actual = runGpu(pass, g, transition, t, seconds);
      std::ostringstream label;
      label << "node (transition " << transition << ", t = " << t << ")";
      const std::string name = label.str();
      EXPECT_TRUE(closeElements(actual.controlPoints, expected.controlPoints, name.c_str(), 2e-6f, 1e-5f));
      EXPECT_TRUE(closeElements(actual.wisps, expected.wisps, "wisp", 1e-6f, 1e-6f));
    }
  // The tolerance is tight enough to see a wrong easing on one axis.
  KeyCase wrong = c;
  for (auto& k : wrong.transitions) k.easeStartMask ^= 1u;
  EXPECT_FALSE(closeElements(runGpu(pass, g, 0, 0.13f, 3.96f).controlPoints,
                             runCpu(patch, wrong, 0, 0.13f, 3.96f).controlPoints, "node", 2e-6f, 1e-5f));
  // The case must exercise the noise: halfway, it moves the tips off the straight path.
  KeyCase quiet = c;
  for (auto& k : quiet.transitions) k.noiseAmplitude = 0.0f;
  const Result noisy = runCpu(patch, c, 1, 0.5f, 4.7f);
  const Result straight = runCpu(patch, quiet, 1, 0.5f, 4.7f);
  float largest = 0.0f;
  for (std::size_t i = 0; i < noisy.controlPoints.size(); ++i)
    largest = std::max(largest, glm::length(glm::vec3(noisy.controlPoints[i].position - straight.controlPoints[i].position)));
  EXPECT_GT(largest, 1e-3f) << "the drag noise must be visible halfway";
}

TEST_F(KeyFrameLockstep, EveryKeyPlaysBackAsSketched) {
  const compute::ScalpPatch patch = capPatch();
  const KeyCase c = makeKeyCase(patch, 37, 23u);
  const Gpu g = upload(patch, c);
  const compute::KeyFrameInterpolatePass pass = makePass(g, c);
  for (std::uint32_t key = 0; key < kKeys; ++key) {
    // A key's own frame: t = 0 of the transition leaving it, t = 1 of the last one for the last key.
    const std::uint32_t transition = key + 1 < kKeys ? key : key - 1;
    const Result played = runGpu(pass, g, transition, key + 1 < kKeys ? 0.0f : 1.0f, 12.25f + static_cast<float>(key));
    for (std::uint32_t w = 0; w < c.trackCount; ++w) {
      const gpu::KeyTransitionGpu& k = c.transitions[std::size_t{transition} * c.trackCount + w];
      const glm::vec2 uv = key == transition ? glm::vec2(k.rootUV.x, k.rootUV.y) : glm::vec2(k.rootUV.z, k.rootUV.w);
      EXPECT_EQ(played.wisps[w].rootUV, uv) << "track " << w << " at key " << key;
      for (std::uint32_t j = 0; j < k.nodeCount; ++j) {
        const gpu::ControlPointGpu& want = c.keyNodes[std::size_t{key} * c.nodesPerKey + k.firstNode + j];
        const gpu::ControlPointGpu& got = played.controlPoints[k.firstNode + j];
        EXPECT_LE(glm::length(glm::vec3(got.position - want.position)), 1e-6f) << "track " << w << " node " << j << " key " << key;
        EXPECT_FLOAT_EQ(got.closeness, want.closeness);
        EXPECT_FLOAT_EQ(got.fuzziness, want.fuzziness);
      }
    }
  }
}

// With the head: the in-betweens of seeded tracks hanging from a cap around the built-in head,
// whose straight paths cross it, pushed out by the kernel as by the reference; no node after a
// root ends closer to the head than the margin or its keys' blended clearance; keys stay exact.
TEST_F(KeyFrameLockstep, InBetweensStayOutOfTheHeadAsTheReference) {
  const compute::ScalpPatch patch = capPatch();
  const KeyCase c = makeKeyCase(patch, 37, 11u);
  static const std::unique_ptr<compute::Head> head = compute::makeProceduralHead();
  const compute::HeadDistanceField field(*head, 64);
  const compute::HeadDistanceBuffers sdf(context(), field);
  const float margin = 0.02f;
  const Gpu g = upload(patch, c);
  const compute::KeyFrameInterpolatePass pass(
      context(), compute::KeyFrameBuffers{&g.patch, &g.transitions, &g.keyNodes, &g.controlPoints, &g.wisps, &sdf},
      c.trackCount, kKeys - 1, c.nodesPerKey, 0, margin);
  std::size_t pushed = 0;
  for (std::uint32_t transition = 0; transition + 1 < kKeys; ++transition)
    for (float t : kFractions) {
      const float seconds = 3.7f + 2.0f * t + static_cast<float>(transition);
      Result expected;
      expected.controlPoints = runCpu(patch, c, transition, t, seconds).controlPoints;
      const Result straight = runCpu(patch, c, transition, t, seconds);
      expected.wisps = c.wisps;
      reference::interpolateKeyFrames(patch, c.transitions, c.keyNodes, c.trackCount, transition, c.nodesPerKey, t,
                                      seconds, expected.controlPoints, expected.wisps, &field, margin);
      const Result actual = runGpu(pass, g, transition, t, seconds);
      std::ostringstream label;
      label << "node (transition " << transition << ", t = " << t << ")";
      // Pushing divides by slopes as small as 1/4 (HeadCollisionLockstepTest): a wider tolerance.
      EXPECT_TRUE(closeElements(actual.controlPoints, expected.controlPoints, label.str().c_str(), 3e-5f, 1e-5f));
      for (std::uint32_t w = 0; w < c.trackCount; ++w) {
        const gpu::KeyTransitionGpu& k = c.transitions[std::size_t{transition} * c.trackCount + w];
        const float fRoot = compute::easedFraction(t, k.easeStartMask != 0u, k.easeEndMask != 0u);
        for (std::uint32_t j = 1; j < k.nodeCount; ++j) {
          const std::size_t i = k.firstNode + j;
          const auto keyDistance = [&](std::uint32_t key) {
            return field.distance(glm::vec3(c.keyNodes[std::size_t{key} * c.nodesPerKey + i].position));
          };
          const float clearance =
              std::min(margin, keyDistance(transition) * (1.0f - fRoot) + keyDistance(transition + 1) * fRoot);
          // Where the keys themselves lie inside the head (the seeded paths are not sketches), the
          // push's Newton steps meet the interpolant's flat inner cells: a looser bound there.
          const float slack = clearance > 0.0f ? 1e-4f : 1e-3f;
          EXPECT_GE(field.distance(glm::vec3(actual.controlPoints[i].position)), clearance - slack)
              << "track " << w << " node " << j << ", transition " << transition << ", t = " << t;
          if (t == 0.0f || t == 1.0f) {
            const gpu::ControlPointGpu& key = c.keyNodes[std::size_t{transition + (t == 1.0f ? 1u : 0u)} * c.nodesPerKey + i];
            EXPECT_LE(glm::length(glm::vec3(actual.controlPoints[i].position - key.position)), 1e-6f)
                << "track " << w << " node " << j << " at its key";
          }
          pushed += straight.controlPoints[i].position != expected.controlPoints[i].position ? 1u : 0u;
        }
      }
    }
  EXPECT_GT(pushed, 20u) << "the case's straight paths must cross the head";
}

TEST_F(KeyFrameLockstep, RefusesBuffersTooSmallForTheCounts) {
  const compute::ScalpPatch patch = capPatch();
  const KeyCase c = makeKeyCase(patch, 5, 3u);
  const Gpu g = upload(patch, c);
  EXPECT_THROW(compute::KeyFrameInterpolatePass(
                   context(), compute::KeyFrameBuffers{&g.patch, &g.transitions, &g.keyNodes, &g.controlPoints, &g.wisps},
                   c.trackCount + 1, kKeys - 1, c.nodesPerKey),
               std::invalid_argument);
  const compute::KeyFrameInterpolatePass pass = makePass(g, c);
  context().submitAndWait([&](VkCommandBuffer cmd) {
    EXPECT_THROW(pass.record(cmd, kKeys - 1, 0.5f, 0.0f), std::out_of_range);
  });
}

// keyframe_hybrid.comp: the same path as keyframe_interpolate.comp, and the rest state the
// reference makes of it, over tracks of varied counts, with a repeated node (a zero-length segment,
// as a growing wisp has at its first frame) and a rotated root frame.
TEST_F(KeyFrameLockstep, HybridInBetweensWriteThePathAndItsRestState) {
  const compute::ScalpPatch patch = capPatch();
  KeyCase c = makeKeyCase(patch, 11, 71u);
  const std::uint32_t track = 3; // 23 nodes: node 3 repeats node 2 at every key
  ASSERT_GE(c.wisps[track].controlPointCount, 4u);
  const std::size_t repeated = c.wisps[track].firstControlPoint + 3;
  for (std::uint32_t k = 0; k < kKeys; ++k)
    c.keyNodes[std::size_t{k} * c.nodesPerKey + repeated] = c.keyNodes[std::size_t{k} * c.nodesPerKey + repeated - 1];
  compute::PhysicsModel model;
  model.masses.assign(c.nodesPerKey, gpu::MassGpu{glm::vec4(9.0f), glm::vec4(9.0f)}); // the kernel sets the roots
  model.rest.resize(c.nodesPerKey);
  model.rootFrames.assign(c.trackCount, gpu::FrameGpu{glm::vec4(1, 0, 0, 0), glm::vec4(0, 1, 0, 0), glm::vec4(0, 0, 1, 0)});
  const float cs = std::cos(0.7f), sn = std::sin(0.7f);
  const std::uint32_t rotatedTrack = 1;
  model.rootFrames[rotatedTrack] = {glm::vec4(cs, sn, 0, 0), glm::vec4(-sn, cs, 0, 0), glm::vec4(0, 0, 1, 0)};
  const Gpu g = upload(patch, c);
  const compute::DynamicsBuffers dynamics(context(), model);
  const compute::KeyFrameInterpolatePass hybrid(
      context(),
      compute::KeyFrameBuffers{&g.patch, &g.transitions, &g.keyNodes, &g.controlPoints, &g.wisps, nullptr,
                               &dynamics.masses, &dynamics.rest, &dynamics.rootFrames},
      c.trackCount, kKeys - 1, c.nodesPerKey);
  ASSERT_TRUE(hybrid.hybrid());

  const Result expected = runCpu(patch, c, 1, 0.4f, 4.4f);
  const Result actual = runGpu(hybrid, g, 1, 0.4f, 4.4f);
  EXPECT_TRUE(closeElements(actual.controlPoints, expected.controlPoints, "node", 2e-6f, 1e-5f));
  std::vector<gpu::MassGpu> masses = model.masses;
  std::vector<gpu::MassRestGpu> rest = model.rest;
  reference::keyFrameTargets(c.wisps, actual.controlPoints, model.rootFrames, masses, rest);
  EXPECT_TRUE(closeElements(engine::readBufferAs<gpu::MassGpu>(context(), dynamics.masses), masses, "mass", 1e-7f));
  EXPECT_TRUE(closeElements(engine::readBufferAs<gpu::MassRestGpu>(context(), dynamics.rest), rest, "rest", 2e-6f));
  // The case has a zero-length segment and a non-trivial frame.
  EXPECT_EQ(rest[repeated].target.w, 0.0f);
  EXPECT_EQ(glm::vec3(rest[repeated].restDirection), glm::vec3(0.0f));
  const std::size_t rotated = c.wisps[rotatedTrack].firstControlPoint + 1;
  const glm::vec3 segment = glm::vec3(actual.controlPoints[rotated].position - actual.controlPoints[rotated - 1].position);
  EXPECT_GT(std::abs(rest[rotated].restDirection.x - glm::normalize(segment).x), 1e-3f);
}

} // namespace
} // namespace hs::test
