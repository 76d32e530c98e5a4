// Plain C++ of every wisp-formation kernel, written independently of the GLSL but in the same order
// of operations, so lockstep tests can compare one GPU pass against one reference step and only
// rounding differs. Each function is one pass: it reads what the pass reads and returns what the
// pass writes.
#pragma once

#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "HairLayout.h"
#include "hair_shared.h"

namespace hs::compute {
class HeadDistanceField;
class ScalpPatch;
}

namespace hs::compute::reference {

std::vector<gpu::StrandRootGpu> spiralRoots(const HairLayout& layout, const ScalpPatch& patch);
// The frames start from the normal of each wisp's skeleton root (its first strand's), which the
// kernels (skeleton_frames.comp, dynamics.comp) take from the patch at the wisp's root (u,v): the
// same point, as the skeleton's spiral radius is 0.
std::vector<gpu::FrameGpu> skeletonFrames(const HairLayout& layout, std::span<const gpu::StrandRootGpu> roots);
std::vector<glm::vec4> imitatorOffsets(const HairLayout& layout, std::span<const gpu::StrandRootGpu> roots,
                                       std::span<const gpu::FrameGpu> frames);
// Perturbs strand points in place, then scales the strands a wisp draws only partly toward their roots.
void fuzziness(const HairLayout& layout, std::vector<glm::vec4>& strandPoints);
// The walk along every strand after fuzziness (strand_lengths.glsl), in place, from each root out:
// with `head`, every point pushed out of it by `margin` (a formed strand's always, an explicit
// strand's only with kLengthsKeep; none that lies on the point before it, a strand collapsed on
// its root); then with kLengthsRecord the segment ending there measured
// into `restLengths` (resized to the strand points, 0 at roots), with kLengthsKeep the point put
// back at that length from the point before it, along the line to where it is (follow the leader),
// and while that falls into the head pushed out and put back again, up to kKeptRounds times.
void walkStrands(const HairLayout& layout, std::vector<glm::vec4>& strandPoints, std::uint32_t lengths,
                 std::vector<float>& restLengths, const HeadDistanceField* head = nullptr, float margin = 0.0f);
std::vector<glm::vec4> splineExpand(const HairLayout& layout, std::span<const glm::vec4> strandPoints);

// The hash the fuzziness kernel uses, restated (PCG output permutation).
std::uint32_t hash(std::uint32_t v);

} // namespace hs::compute::reference
