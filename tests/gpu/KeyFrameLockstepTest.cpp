// Lockstep test of keyframe_interpolate.comp against compute/reference/KeyFrameReference.cpp: one
// dispatch per t over seeded transitions (an odd count, so the bounds guard runs; varied node
// counts, one-node wisps included; every per-axis ease combination), and the property that every
// key plays back as sketched: at t = 0 the output is key A, at t = 1 key B.
#include <array>
#include <cmath>
#include <sstream>
#include <vector>

#include <gtest/gtest.h>

#include "Buffer.h"
#include "FormationFixtures.h"
#include "GpuTest.h"
#include "KeyFrameInterpolatePass.h"
#include "keyframe_shared.h"
#include "reference/KeyFrameReference.h"

namespace hs::test {
namespace {

namespace reference = compute::reference;

struct KeyCase {
  std::vector<gpu::KeyTransitionGpu> transitions;
  std::vector<glm::vec4> from;
  std::vector<glm::vec4> to;
};

// `count` wisps with 1..40 nodes; the start and end masks together run through all 8 values each,
// so every axis sees every (easeStart, easeEnd) pair.
KeyCase makeKeyCase(std::uint32_t count, std::uint32_t seed) {
  KeyCase c;
  SeededRandom random{seed};
  for (std::uint32_t w = 0; w < count; ++w) {
    gpu::KeyTransitionGpu k{};
    k.firstNode = static_cast<std::uint32_t>(c.from.size());
    k.nodeCount = w % 9 == 4 ? 1u : 2u + (w * 7u) % 39u;
    k.easeStartMask = w % 8u;
    k.easeEndMask = (7u - w % 8u + w / 8u) % 8u;
    k.seed = 1000u + 17u * w;
    k.noiseAmplitude = 0.005f + 0.02f * random.next();
    const glm::vec3 rootA(random.next() - 0.5f, random.next() - 0.5f, random.next() - 0.5f);
    const glm::vec3 rootB = rootA + 0.05f * glm::vec3(random.next() - 0.5f, random.next() - 0.5f, random.next() - 0.5f);
    for (std::uint32_t j = 0; j < k.nodeCount; ++j) {
      const float along = k.nodeCount == 1 ? 0.0f : static_cast<float>(j) / static_cast<float>(k.nodeCount - 1);
      const glm::vec3 a = rootA + 0.3f * along * glm::vec3(random.next() - 0.5f, -1.0f, random.next() - 0.5f);
      const glm::vec3 b = rootB + 0.3f * along * glm::vec3(random.next() - 0.5f, -1.0f, random.next() - 0.5f);
      c.from.emplace_back(a, along);
      c.to.emplace_back(b, 0.25f); // w of key B is never read: out.w comes from key A
    }
    c.transitions.push_back(k);
  }
  return c;
}

class KeyFrameLockstep : public GpuTest {
protected:
  struct Gpu {
    engine::Buffer transitions;
    engine::Buffer from;
    engine::Buffer to;
    engine::Buffer out;
  };

  Gpu upload(const KeyCase& c) {
    const std::vector<glm::vec4> sentinel(c.from.size(), glm::vec4(-7.0f));
    return {engine::createStorageBuffer(context(), c.transitions, "key transitions"),
            engine::createStorageBuffer(context(), c.from, "key A nodes"),
            engine::createStorageBuffer(context(), c.to, "key B nodes"),
            engine::createStorageBuffer(context(), sentinel, "in-between nodes")};
  }

  std::vector<glm::vec4> runGpu(const compute::KeyFrameInterpolatePass& pass, const engine::Buffer& out, float t,
                                float seconds) {
    context().submitAndWait([&](VkCommandBuffer cmd) { pass.record(cmd, t, seconds); });
    return engine::readBufferAs<glm::vec4>(context(), out);
  }
};

constexpr std::array<float, 5> kFractions{0.0f, 0.13f, 0.5f, 0.87f, 1.0f};

TEST_F(KeyFrameLockstep, CaseCoversEveryEaseCombination) {
  const KeyCase c = makeKeyCase(37, 11u);
  for (std::uint32_t axis = 0; axis < 3; ++axis) {
    std::array<bool, 4> seen{};
    for (const auto& k : c.transitions)
      seen[((k.easeStartMask >> axis) & 1u) * 2u + ((k.easeEndMask >> axis) & 1u)] = true;
    for (std::size_t combo = 0; combo < 4; ++combo) EXPECT_TRUE(seen[combo]) << "axis " << axis << " combo " << combo;
  }
  std::array<bool, 8> startSeen{};
  std::array<bool, 8> endSeen{};
  for (const auto& k : c.transitions) {
    startSeen[k.easeStartMask] = true;
    endSeen[k.easeEndMask] = true;
  }
  for (std::size_t m = 0; m < 8; ++m) EXPECT_TRUE(startSeen[m] && endSeen[m]) << "mask " << m;
}

TEST_F(KeyFrameLockstep, InBetweensMatchTheReference) {
  const KeyCase c = makeKeyCase(37, 11u); // 37: not a multiple of the workgroup size
  Gpu g = upload(c);
  const compute::KeyFrameInterpolatePass pass(context(), g.transitions, static_cast<std::uint32_t>(c.transitions.size()),
                                              g.from, g.to, g.out);
  for (float t : kFractions) {
    const float seconds = 3.7f + 2.0f * t;
    std::vector<glm::vec4> expected(c.from.size(), glm::vec4(-7.0f));
    reference::interpolateKeyFrames(c.transitions, c.from, c.to, t, seconds, expected);
    const std::vector<glm::vec4> actual = runGpu(pass, g.out, t, seconds);
    std::ostringstream label;
    label << "node (t = " << t << ")";
    const std::string name = label.str();
    EXPECT_TRUE(closeElements(actual, expected, name.c_str(), 2e-6f, 1e-5f));
  }
  // The tolerance is tight enough to see a wrong easing on one axis.
  {
    std::vector<gpu::KeyTransitionGpu> wrong = c.transitions;
    for (auto& k : wrong) k.easeStartMask ^= 1u;
    std::vector<glm::vec4> misEased(c.from.size(), glm::vec4(-7.0f));
    reference::interpolateKeyFrames(wrong, c.from, c.to, 0.13f, 3.96f, misEased);
    EXPECT_FALSE(closeElements(runGpu(pass, g.out, 0.13f, 3.96f), misEased, "node", 2e-6f, 1e-5f));
  }
  // The case must exercise the noise: halfway, it moves the tips off the straight path.
  std::vector<glm::vec4> noisy(c.from.size());
  reference::interpolateKeyFrames(c.transitions, c.from, c.to, 0.5f, 4.7f, noisy);
  std::vector<gpu::KeyTransitionGpu> quiet = c.transitions;
  for (auto& k : quiet) k.noiseAmplitude = 0.0f;
  std::vector<glm::vec4> straight(c.from.size());
  reference::interpolateKeyFrames(quiet, c.from, c.to, 0.5f, 4.7f, straight);
  float largest = 0.0f;
  for (std::size_t i = 0; i < noisy.size(); ++i) largest = std::max(largest, glm::length(glm::vec3(noisy[i] - straight[i])));
  EXPECT_GT(largest, 1e-3f) << "the drag noise must be visible halfway";
}

TEST_F(KeyFrameLockstep, EveryKeyPlaysBackAsSketched) {
  const KeyCase c = makeKeyCase(37, 23u);
  Gpu g = upload(c);
  const compute::KeyFrameInterpolatePass pass(context(), g.transitions, static_cast<std::uint32_t>(c.transitions.size()),
                                              g.from, g.to, g.out);
  std::vector<glm::vec4> keyA = c.from;
  std::vector<glm::vec4> keyB = c.to;
  for (std::size_t i = 0; i < keyB.size(); ++i) keyB[i].w = c.from[i].w; // out.w is along, from key A
  EXPECT_TRUE(closeElements(runGpu(pass, g.out, 0.0f, 12.25f), keyA, "node at key A (t = 0)", 1e-6f, 0.0f));
  EXPECT_TRUE(closeElements(runGpu(pass, g.out, 1.0f, 13.25f), keyB, "node at key B (t = 1)", 1e-6f, 0.0f));
}

TEST_F(KeyFrameLockstep, RefusesTooFewTransitions) {
  const KeyCase c = makeKeyCase(5, 3u);
  Gpu g = upload(c);
  EXPECT_THROW(compute::KeyFrameInterpolatePass(context(), g.transitions, 6u, g.from, g.to, g.out),
               std::invalid_argument);
}

} // namespace
} // namespace hs::test
