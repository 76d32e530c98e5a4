// Easing profiles and the direction check (§4.2.4).
#include "KeyFrameEasing.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace hs::compute {

namespace {

constexpr float kTwoPi = 2.0f * std::numbers::pi_v<float>;

// t - sin(2 pi t)/(2 pi) on [0, 1/2]; the upper half is 1 - f(1 - t) (the profile is point
// symmetric about (1/2, 1/2)), which keeps the last frames from rounding past 1.
float bothEndsLowerHalf(float t) { return t - std::sin(kTwoPi * t) / kTwoPi; }

} // namespace

float easedFraction(float t, bool easeStart, bool easeEnd) {
  if (!(t > 0.0f)) return 0.0f; // also NaN
  if (t >= 1.0f) return 1.0f;
  float f = t;
  if (easeStart && easeEnd) {
    f = t <= 0.5f ? bothEndsLowerHalf(t) : 1.0f - bothEndsLowerHalf(1.0f - t);
  } else if (easeStart) {
    f = t * t * (2.0f - t);
  } else if (easeEnd) {
    const float r = 1.0f - t; // mirror of the start-only profile
    f = 1.0f - r * r * (2.0f - r);
  }
  return std::clamp(f, 0.0f, 1.0f);
}

float easedSpeed(float t, bool easeStart, bool easeEnd) {
  t = std::clamp(t, 0.0f, 1.0f);
  if (easeStart && easeEnd) return 1.0f - std::cos(kTwoPi * t);
  if (easeStart) return t * (4.0f - 3.0f * t);
  if (easeEnd) return (1.0f - t) * (1.0f + 3.0f * t);
  return 1.0f;
}

glm::vec3 easedFractions(float t, glm::bvec3 easeStart, glm::bvec3 easeEnd) {
  return {easedFraction(t, easeStart.x, easeEnd.x), easedFraction(t, easeStart.y, easeEnd.y),
          easedFraction(t, easeStart.z, easeEnd.z)};
}

glm::bvec3 directionReverses(std::span<const glm::vec3> before, std::span<const glm::vec3> at,
                             std::span<const glm::vec3> after) {
  if (at.empty() || before.size() != at.size() || after.size() != at.size()) {
    throw std::invalid_argument("directionReverses: the wisp needs the same non-zero node count at all three "
                                "keys (got " + std::to_string(before.size()) + ", " +
                                std::to_string(at.size()) + ", " + std::to_string(after.size()) + ")");
  }
  glm::vec3 into(0.0f);
  glm::vec3 outOf(0.0f);
  for (std::size_t i = 0; i < at.size(); ++i) {
    into += at[i] - before[i];
    outOf += after[i] - at[i];
  }
  // Only signs matter, so the sums stand in for the means.
  glm::bvec3 reverses(false);
  for (int axis = 0; axis < 3; ++axis) {
    reverses[axis] = (into[axis] > 0.0f && outOf[axis] < 0.0f) || (into[axis] < 0.0f && outOf[axis] > 0.0f);
  }
  return reverses;
}

} // namespace hs::compute
