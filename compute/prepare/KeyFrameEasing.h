// Slow-in/slow-out and the direction check of §4.2.4. A transition from one key to the next runs
// over n_ib in-between frames; frame f (0 = the first key, n_ib + 1 = the next key) sits at
// t = f / (n_ib + 1), and each node coordinate moves from its value at the first key by
// easedFraction(t, ...) of the way to its value at the next key.
//
// The paper's Eqs. 5-6 as printed give a speed factor 2 - |s_i| in (1, 2] that falls linearly over
// the transition and overshoots the key (docs/keyframes.md has the numbers); these profiles do what
// its text describes instead. Float math only, so the interpolation kernel can restate them.
#pragma once

#include <span>

#include <glm/glm.hpp>

namespace hs::compute {

// The fraction of the path covered at t in [0,1] (t outside is clamped). Exactly 0 at t = 0 and
// exactly 1 at t = 1, non-decreasing, C1, with zero speed at an eased end:
//   both ends eased: t - sin(2 pi t) / (2 pi); speed 1 - cos(2 pi t): 0 at both ends, exactly
//                    twice the linear speed at the middle.
//   start only:      2t^2 - t^3;  speed 4t - 3t^2: 0 at the start, the linear speed (1) at the end.
//   end only:        t + t^2 - t^3 (the mirror); speed 1 at the start, 0 at the end.
//   neither:         t.
// At a non-eased end the speed is the linear one, so an eased transition joins a linear one with
// no jump in speed when both cover the same distance per frame.
float easedFraction(float t, bool easeStart, bool easeEnd);

// d easedFraction / dt: the speed as a multiple of the linear speed.
float easedSpeed(float t, bool easeStart, bool easeEnd);

// easedFraction per axis, for the per-axis easing that directionReverses() selects.
glm::vec3 easedFractions(float t, glm::bvec3 easeStart, glm::bvec3 easeEnd);

// The direction check at a key: the mean motion of the wisp's nodes into the key (at - before) and
// out of it (after - at), per axis x, y, z; true where the two means have strictly opposite signs.
// A zero mean on either side (the wisp does not move along that axis there) is no reversal, and
// the sign is compared exactly, without a threshold. The three spans hold the same wisp's nodes
// (resampled to a common count) at the previous key, this key and the next key. Easing applies to
// an axis at a key only where it reverses there: easeEnd of the transition into the key and
// easeStart of the transition out of it. Throws std::invalid_argument for empty spans or spans of
// different sizes.
glm::bvec3 directionReverses(std::span<const glm::vec3> before, std::span<const glm::vec3> at,
                             std::span<const glm::vec3> after);

} // namespace hs::compute
