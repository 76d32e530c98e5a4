// Plain C++ of the key-frame kernels (keyframe_interpolate.comp, keyframe_hybrid.comp), written
// apart from compute/prepare's KeyFrameEasing and DragNoise (the easing and noise are restated in
// KeyFrameMotion) in the kernels' order of operations, so the lockstep tests check the GLSL
// against an independent statement of the rules and only rounding (sin, the patch evaluation)
// differs. Only the scalp patch, the kernel's geometry input, is evaluated by ScalpPatch itself.
#pragma once

#include <cstdint>
#include <span>

#include <glm/glm.hpp>

#include "keyframe_shared.h"

namespace hs::compute {
class HeadDistanceField;
class ScalpPatch;
}

namespace hs::compute::reference {

// The in-between at fraction t of transition `transition` (key A = transition, key B = next) and
// timeline time `seconds`: writes controlPoints[firstNode .. +nodeCount) of every track and
// wisps[track].rootUV; other entries are left as they are. `transitions` holds trackCount entries
// per transition, `keyNodes` nodesPerKey nodes per key. Throws std::invalid_argument if an index
// falls outside the spans. With `head`, every node after a root is pushed out of the head to
// min(margin, its distance at key A and at key B blended by the root's fraction).
void interpolateKeyFrames(const ScalpPatch& patch, std::span<const gpu::KeyTransitionGpu> transitions,
                          std::span<const gpu::ControlPointGpu> keyNodes, std::uint32_t trackCount,
                          std::uint32_t transition, std::uint32_t nodesPerKey, float t, float seconds,
                          std::span<gpu::ControlPointGpu> controlPoints, std::span<gpu::WispGpu> wisps,
                          const HeadDistanceField* head = nullptr, float margin = 0.0f);

// The hybrid's rest state from this frame's key-frame path (keyframe_hybrid.comp): for every
// wisp, the root mass placed on the path's root (not moving), and every later mass's target, rest
// length and rest direction (in the wisp's root frame) taken from the path; detail vectors zero.
void keyFrameTargets(std::span<const gpu::WispGpu> wisps, std::span<const gpu::ControlPointGpu> controlPoints,
                     std::span<const gpu::FrameGpu> rootFrames, std::span<gpu::MassGpu> masses,
                     std::span<gpu::MassRestGpu> rest);

} // namespace hs::compute::reference
