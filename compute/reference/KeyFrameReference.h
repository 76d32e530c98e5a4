// Plain C++ of the key-frame interpolation kernel (keyframe_interpolate.comp), built on the host
// rules themselves (KeyFrameEasing, DragNoise) in the kernel's order of operations, so the lockstep
// test compares the GLSL restatement with them and only rounding (GLSL sin) differs.
#pragma once

#include <span>

#include <glm/glm.hpp>

#include "keyframe_shared.h"

namespace hs::compute::reference {

// Writes out[firstNode .. +nodeCount) of every transition (wisp index = its position in
// `transitions`) at fraction t of the transition and timeline time `seconds`; other nodes of `out`
// are left as they are. Throws std::invalid_argument if a transition's nodes lie outside the
// spans or the spans differ in size.
void interpolateKeyFrames(std::span<const gpu::KeyTransitionGpu> transitions, std::span<const glm::vec4> from,
                          std::span<const glm::vec4> to, float t, float seconds, std::span<glm::vec4> out);

} // namespace hs::compute::reference
