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
class ScalpPatch;
}

namespace hs::compute::reference {

std::vector<gpu::StrandRootGpu> spiralRoots(const HairLayout& layout, const ScalpPatch& patch);
std::vector<gpu::FrameGpu> skeletonFrames(const HairLayout& layout, std::span<const gpu::StrandRootGpu> roots);
std::vector<glm::vec4> imitatorOffsets(const HairLayout& layout, std::span<const gpu::StrandRootGpu> roots,
                                       std::span<const gpu::FrameGpu> frames);
// Perturbs strand points in place.
void fuzziness(const HairLayout& layout, std::vector<glm::vec4>& strandPoints);
std::vector<glm::vec4> splineExpand(const HairLayout& layout, std::span<const glm::vec4> strandPoints);

// The hash the fuzziness kernel uses, restated (PCG output permutation).
std::uint32_t hash(std::uint32_t v);

} // namespace hs::compute::reference
