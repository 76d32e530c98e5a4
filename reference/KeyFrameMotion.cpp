// Easing and drag noise of keyframe_interpolate.comp, in plain C++ from the GLSL; see KeyFrameMotion.h.
#include "KeyFrameMotion.h"

#include <algorithm>
#include <cmath>

#include "FormationReference.h" // reference::hash, this folder's own statement of hash.glsl

namespace hs::compute::reference {
namespace {

// The GLSL spells pi as a double literal; as a float constant it rounds to the nearest float.
constexpr float kPi = static_cast<float>(3.14159265358979323846);
constexpr float kTwoPi = 2.0f * kPi;

constexpr std::uint32_t kWaves = 3u; // sinusoids per axis
constexpr float kMinHz = 0.5f;
constexpr float kMaxHz = 2.0f;

// GLSL clamp(x, lo, hi) is defined as min(max(x, lo), hi).
float clampUnit(float x) { return std::min(std::max(x, 0.0f), 1.0f); }

// hash.glsl's unitFloat: the top 24 bits scaled into [0,1).
float unitFloat(std::uint32_t h) { return static_cast<float>(h >> 8u) * (1.0f / 16777216.0f); }

float lowerHalf(float t) { return t - std::sin(kTwoPi * t) / kTwoPi; }

// One axis of the noise before the along^2 scaling, as dragNoiseAxis() sums it.
float noiseAxis(std::uint32_t stream, std::uint32_t axis, float seconds) {
  float sum = 0.0f;
  for (std::uint32_t wave = 0u; wave < kWaves; ++wave) {
    const std::uint32_t h = hash(stream + axis * kWaves + wave);
    const float hz = kMinHz + (kMaxHz - kMinHz) * unitFloat(h);
    const float phase = unitFloat(hash(h)); // in turns
    const float turns = hz * seconds + phase;
    // Reduced to one turn before the 2 pi, as the kernel does, so long playback keeps its bits.
    sum += std::sin(kTwoPi * (turns - std::floor(turns)));
  }
  return sum / static_cast<float>(kWaves);
}

} // namespace

float keyEasedFraction(float t, bool easeStart, bool easeEnd) {
  if (!(t > 0.0f)) return 0.0f;
  if (t >= 1.0f) return 1.0f;
  float f = t;
  if (easeStart && easeEnd) {
    // The upper half mirrored, so the last frames do not round past 1.
    f = t <= 0.5f ? lowerHalf(t) : 1.0f - lowerHalf(1.0f - t);
  } else if (easeStart) {
    f = t * t * (2.0f - t);
  } else if (easeEnd) {
    const float r = 1.0f - t;
    f = 1.0f - r * r * (2.0f - r);
  }
  return clampUnit(f);
}

glm::vec3 keyDragNoise(std::uint32_t seed, std::uint32_t track, float along, float seconds, float amplitude) {
  const float a = clampUnit(along);
  const float scale = amplitude * a * a;
  if (scale == 0.0f) return glm::vec3(0.0f);
  const std::uint32_t stream = hash(hash(seed) ^ track);
  const glm::vec3 offset(noiseAxis(stream, 0u, seconds), noiseAxis(stream, 1u, seconds),
                         noiseAxis(stream, 2u, seconds));
  return offset * scale;
}

float keyNoiseFade(float t) {
  const float c = clampUnit(t);
  // Symmetric about one half, so t = 1 gives sin(0) = 0 exactly rather than sin(pi) rounded.
  return std::sin(kPi * std::min(c, 1.0f - c));
}

} // namespace hs::compute::reference
