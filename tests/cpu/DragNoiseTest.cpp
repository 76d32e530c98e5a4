// Viscous air drag noise (§4.2.4): smooth in time, zero at the root, largest at the tip, seeded.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include <glm/glm.hpp>

#include "DragNoise.h"

using hs::compute::dragNoise;
using hs::compute::keyFade;

namespace {

constexpr float kAmplitude = 0.01f;
constexpr float kFrame = 1.0f / 60.0f;
constexpr int kFrames = 600; // ten seconds at 60 fps

float largestComponent(glm::vec3 v) { return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)}); }

bool sameBits(glm::vec3 a, glm::vec3 b) { return std::memcmp(&a, &b, sizeof(glm::vec3)) == 0; }

} // namespace

TEST(DragNoise, IsZeroAtTheRoot) {
  for (int f = 0; f < kFrames; ++f) {
    const glm::vec3 n = dragNoise(7u, 3u, 0.0f, static_cast<float>(f) * kFrame, kAmplitude);
    EXPECT_EQ(n, glm::vec3(0.0f)) << "frame " << f;
  }
  EXPECT_EQ(dragNoise(7u, 3u, 0.5f, 1.0f, 0.0f), glm::vec3(0.0f));
}

TEST(DragNoise, GrowsWithTheSquareOfTheDistanceAlongAndIsLargestAtTheTip) {
  float largest[5] = {};
  const float along[5] = {0.0f, 0.25f, 0.5f, 0.75f, 1.0f};
  for (int f = 0; f < kFrames; ++f) {
    const float time = static_cast<float>(f) * kFrame;
    const glm::vec3 tip = dragNoise(11u, 2u, 1.0f, time, kAmplitude);
    for (int i = 0; i < 5; ++i) {
      const glm::vec3 n = dragNoise(11u, 2u, along[i], time, kAmplitude);
      // The same wave along the wisp, scaled by along^2.
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(n[c], tip[c] * along[i] * along[i], 1e-8f) << "along " << along[i] << " frame " << f;
      }
      largest[i] = std::max(largest[i], glm::length(n));
    }
  }
  for (int i = 0; i + 1 < 5; ++i) EXPECT_LT(largest[i], largest[i + 1]) << "along " << along[i];
  EXPECT_EQ(largest[0], 0.0f);
  EXPECT_GT(largest[4], 0.3f * kAmplitude); // it does move noticeably at the tip
  // Outside [0,1] is clamped: no growth past the tip.
  EXPECT_EQ(dragNoise(11u, 2u, 1.5f, 0.3f, kAmplitude), dragNoise(11u, 2u, 1.0f, 0.3f, kAmplitude));
}

TEST(DragNoise, StaysWithinTheAmplitude) {
  for (std::uint32_t wisp = 0; wisp < 20; ++wisp) {
    for (int f = 0; f < kFrames; f += 7) {
      const glm::vec3 n = dragNoise(5u, wisp, 1.0f, static_cast<float>(f) * kFrame, kAmplitude);
      EXPECT_LE(largestComponent(n), kAmplitude * (1.0f + 1e-6f)) << "wisp " << wisp << " frame " << f;
    }
  }
}

TEST(DragNoise, IsSmoothInTimeNotPerFrameJitter) {
  // Each axis is a mean of sinusoids of at most 2 Hz: it changes by at most amplitude * 2 pi * 2 Hz
  // per second, about 0.21 amplitude per 60 Hz frame, and second differences are far smaller still.
  for (std::uint32_t wisp = 0; wisp < 10; ++wisp) {
    float lowest = kAmplitude;
    float highest = -kAmplitude;
    for (int f = 0; f + 2 < kFrames; ++f) {
      const float t = static_cast<float>(f) * kFrame;
      const glm::vec3 a = dragNoise(3u, wisp, 1.0f, t, kAmplitude);
      const glm::vec3 b = dragNoise(3u, wisp, 1.0f, t + kFrame, kAmplitude);
      const glm::vec3 c = dragNoise(3u, wisp, 1.0f, t + 2.0f * kFrame, kAmplitude);
      EXPECT_LT(largestComponent(b - a), 0.22f * kAmplitude) << "wisp " << wisp << " frame " << f;
      EXPECT_LT(largestComponent(c - 2.0f * b + a), 0.05f * kAmplitude) << "wisp " << wisp << " frame " << f;
      lowest = std::min(lowest, a.x);
      highest = std::max(highest, a.x);
    }
    EXPECT_GT(highest - lowest, 0.5f * kAmplitude) << "wisp " << wisp << " barely moves";
  }
}

TEST(DragNoise, SameSeedReplaysIdenticallyAndOtherSeedsOrWispsDiffer) {
  int seedDiffers = 0;
  int wispDiffers = 0;
  for (int f = 0; f < 120; ++f) {
    const float t = 0.37f + static_cast<float>(f) * kFrame;
    const glm::vec3 n = dragNoise(42u, 9u, 0.8f, t, kAmplitude);
    EXPECT_TRUE(sameBits(n, dragNoise(42u, 9u, 0.8f, t, kAmplitude))) << "frame " << f;
    seedDiffers += largestComponent(n - dragNoise(43u, 9u, 0.8f, t, kAmplitude)) > 0.01f * kAmplitude ? 1 : 0;
    wispDiffers += largestComponent(n - dragNoise(42u, 10u, 0.8f, t, kAmplitude)) > 0.01f * kAmplitude ? 1 : 0;
  }
  EXPECT_GT(seedDiffers, 100);
  EXPECT_GT(wispDiffers, 100);
}

TEST(DragNoise, AxesAreIndependent) {
  float dx = 0.0f;
  for (int f = 0; f < kFrames; f += 5) {
    const glm::vec3 n = dragNoise(1u, 0u, 1.0f, static_cast<float>(f) * kFrame, kAmplitude);
    dx = std::max({dx, std::abs(n.x - n.y), std::abs(n.y - n.z)});
  }
  EXPECT_GT(dx, 0.1f * kAmplitude);
}

TEST(DragNoise, KeyFadeVanishesOnTheKeys) {
  EXPECT_EQ(keyFade(0.0f), 0.0f);
  EXPECT_EQ(keyFade(1.0f), 0.0f);
  EXPECT_EQ(keyFade(-0.2f), 0.0f);
  EXPECT_EQ(keyFade(1.2f), 0.0f);
  EXPECT_FLOAT_EQ(keyFade(0.5f), 1.0f);
  for (int i = 0; i <= 100; ++i) {
    const float t = static_cast<float>(i) / 100.0f;
    EXPECT_GE(keyFade(t), 0.0f);
    EXPECT_NEAR(keyFade(t), std::sin(3.14159265f * t), 1e-6f) << "t " << t;
  }
}
