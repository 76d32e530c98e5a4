// Explicit (imported) strands of a wisp: each point's offset from the skeleton, expressed in the
// rotation-minimising frame of the skeleton control point it follows, so that the formation passes
// rebuild the strand exactly at rest and carry it along when the skeleton moves (hair_shared.h,
// kStrandExplicit; the rules are in docs/import.md).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "hair_shared.h"

namespace hs::compute {

// The frames skeleton_frames.comp builds along a skeleton at rest: double reflection from the
// surface normal at the root (made perpendicular to the first tangent).
std::vector<gpu::FrameGpu> skeletonRestFrames(std::span<const glm::vec3> skeleton, glm::vec3 rootNormal);

// Which skeleton control point each point of `strand` follows: the one at the nearest fraction of
// the skeleton's length to the point's fraction of the strand's length (0 for the root).
std::vector<std::uint32_t> followedSkeletonPoints(std::span<const glm::vec3> skeleton, std::span<const glm::vec3> strand);

// One vec4 per point of `strand`: the root itself (xyz, w = 0), then for each later point the
// offset from the followed skeleton point in its frame (x normal, y binormal, z tangent) and w = the
// followed point's index.
std::vector<glm::vec4> explicitOffsets(std::span<const glm::vec3> skeleton, std::span<const gpu::FrameGpu> frames,
                                       std::span<const glm::vec3> strand);

} // namespace hs::compute
