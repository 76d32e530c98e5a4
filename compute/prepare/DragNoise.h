// The viscous air drag noise of §4.2.4: a smooth, seeded random offset added to each node on its
// key-frame path, small near the scalp and largest at the tip, so moving hair waves instead of
// sliding like a stick. Float math and integer hashing only (Hash.h), so the interpolation kernel
// can restate it in GLSL; std::sin and GLSL sin differ in the last bits, so a lockstep test of that
// kernel compares with a tolerance.
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

namespace hs::compute {

inline constexpr std::uint32_t kDragNoiseWaves = 3;     // sinusoids per axis
inline constexpr float kDragNoiseMinHz = 0.5f;
inline constexpr float kDragNoiseMaxHz = 2.0f;

// The offset of the node at `along` (0 at the root, 1 at the tip; clamped to [0,1]) of wisp
// `wisp` at playback time `time` (seconds). Per axis, the mean of kDragNoiseWaves sinusoids whose
// frequencies (uniform in [0.5, 2] Hz) and phases come from pcgHash of (seed, wisp, axis, wave);
// the sum is scaled by amplitude * along^2. Each component is bounded by amplitude and changes
// by at most amplitude * 2 pi * 2 Hz per second, so it is smooth in time, not per-frame jitter.
// Exactly zero at the root; the same arguments always give the same bits.
glm::vec3 dragNoise(std::uint32_t seed, std::uint32_t wisp, float along, float time, float amplitude);

// sin(pi t) for t in [0,1] (clamped): the weight of the noise over a transition, exactly 0 on the
// keys themselves so that each transition lands exactly on the next key, and 1 halfway.
float keyFade(float t);

} // namespace hs::compute
