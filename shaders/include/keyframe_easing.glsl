// Slow-in/slow-out profiles of §4.2.4, restated line for line from compute/prepare/KeyFrameEasing.cpp
// (easedFraction); docs/keyframes.md has the table of profiles.
#ifndef HAIRSKETCH_KEYFRAME_EASING_GLSL
#define HAIRSKETCH_KEYFRAME_EASING_GLSL

const float kEasingTwoPi = 2.0 * 3.14159265358979323846;

// t - sin(2 pi t)/(2 pi) on [0, 1/2]; the upper half is 1 - f(1 - t), so the last frames do not
// round past 1.
float bothEndsLowerHalf(float t) { return t - sin(kEasingTwoPi * t) / kEasingTwoPi; }

float easedFraction(float t, bool easeStart, bool easeEnd) {
  if (!(t > 0.0)) return 0.0; // also NaN
  if (t >= 1.0) return 1.0;
  float f = t;
  if (easeStart && easeEnd) {
    f = t <= 0.5 ? bothEndsLowerHalf(t) : 1.0 - bothEndsLowerHalf(1.0 - t);
  } else if (easeStart) {
    f = t * t * (2.0 - t);
  } else if (easeEnd) {
    float r = 1.0 - t; // mirror of the start-only profile
    f = 1.0 - r * r * (2.0 - r);
  }
  return clamp(f, 0.0, 1.0);
}

#endif
