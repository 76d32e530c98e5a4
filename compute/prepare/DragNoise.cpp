// Drag noise (§4.2.4): sums of seeded sinusoids, restatable in GLSL line by line.
#include "DragNoise.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "Hash.h"

namespace hs::compute {

namespace {

constexpr float kTwoPi = 2.0f * std::numbers::pi_v<float>;

// GLSL's fract().
float fract(float x) { return x - std::floor(x); }

} // namespace

glm::vec3 dragNoise(std::uint32_t seed, std::uint32_t wisp, float along, float time, float amplitude) {
  const float a = std::clamp(along, 0.0f, 1.0f);
  const float scale = amplitude * a * a;
  if (scale == 0.0f) return glm::vec3(0.0f);

  const std::uint32_t stream = pcgHash(pcgHash(seed) ^ wisp);
  glm::vec3 offset(0.0f);
  for (std::uint32_t axis = 0; axis < 3; ++axis) {
    float sum = 0.0f;
    for (std::uint32_t wave = 0; wave < kDragNoiseWaves; ++wave) {
      const std::uint32_t h = pcgHash(stream + axis * kDragNoiseWaves + wave);
      const float hz = kDragNoiseMinHz + (kDragNoiseMaxHz - kDragNoiseMinHz) * unitFloat(h);
      const float phase = unitFloat(pcgHash(h)); // in turns
      // Reduce to one turn before scaling by 2 pi, so long playback keeps its precision.
      sum += std::sin(kTwoPi * fract(hz * time + phase));
    }
    offset[static_cast<int>(axis)] = sum / static_cast<float>(kDragNoiseWaves);
  }
  return offset * scale;
}

float keyFade(float t) {
  const float c = std::clamp(t, 0.0f, 1.0f);
  // Symmetric about 1/2, so t = 1 gives sin(0) = 0 exactly rather than sin(pi) rounded.
  return std::sin(std::numbers::pi_v<float> * std::min(c, 1.0f - c));
}

} // namespace hs::compute
