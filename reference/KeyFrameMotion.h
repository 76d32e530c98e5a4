// The motion rules of the key-frame interpolation kernel (§4.2.4), restated from the GLSL
// (keyframe_easing.glsl, drag_noise.glsl, hash.glsl) rather than taken from compute/prepare's
// KeyFrameEasing and DragNoise: the lockstep test of keyframe_interpolate.comp then checks the
// kernel against a second, separately written statement of the rules instead of against the code
// the GLSL was transcribed from. Same operations in the same order as the GLSL, so only rounding
// (sin, fused multiply-adds) differs.
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

namespace hs::compute::reference {

// Slow-in/slow-out: the fraction of the way from key A to key B at t (clamped to [0,1]; NaN gives
// 0). Both ends eased: t - sin(2 pi t)/(2 pi), mirrored as 1 - f(1 - t) above one half; start only:
// t^2 (2 - t); end only: its mirror; neither: t.
float keyEasedFraction(float t, bool easeStart, bool easeEnd);

// The viscous drag noise of track `track` at the node `along` its length (0 root, 1 tip) at
// timeline time `seconds`: per axis the mean of three seeded sinusoids (0.5 to 2 Hz), scaled by
// amplitude * along^2.
glm::vec3 keyDragNoise(std::uint32_t seed, std::uint32_t track, float along, float seconds, float amplitude);

// The noise's weight over a transition: sin(pi t), exactly 0 on both keys.
float keyNoiseFade(float t);

} // namespace hs::compute::reference
