// Physical and detail components of a skeleton strand (§4.1.1, Fig. 6). Each control point is
// projected onto the regression axis from the root to the last control point: the projections are
// the physical masses, joined by physical components that keep their length; the detail vectors
// from masses to control points carry the sketched style (waves, curls) and are stored in frames
// that travel along the mass chain, so a curl keeps its shape while the chain swings.
//
// Two things the paper leaves open: where projections run backward (a curl, a loop made into a
// helix) masses keep their order with a minimum spacing; and where the straight axis would pass
// through the head (long hair combed over the skull), the axis is split at the control point
// farthest from it until every piece stays outside, so masses never start inside the head.
#pragma once

#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "StrokeCapture.h"
#include "hair_shared.h"

namespace hs::compute {

class Head;

struct DecompositionOptions {
  float minSpacingFraction = 0.25f; // minimum mass spacing, as a fraction of the mean spacing
  float headMargin = 0.003f;        // axis pieces stay this far outside the head
};

struct Decomposition {
  gpu::FrameGpu rootFrame;               // fixed to the head: tangent along the first physical segment
  std::vector<glm::vec3> masses;         // one per control point, at rest
  std::vector<gpu::MassRestGpu> rest;    // rest lengths, rest directions, detail vectors
  std::size_t axisPieces = 1;
};

// `head` may be null (no splitting of the axis). Throws std::invalid_argument for fewer than 2
// points or a non-finite point.
Decomposition decomposeStrand(std::span<const CapturedPoint> points, glm::vec3 rootNormal, const Head* head,
                              const DecompositionOptions& options = {});

// Rest lengths, rest directions (in the root frame) and detail vectors of masses placed along
// `points` (used again when masses are moved after decomposition).
std::vector<gpu::MassRestGpu> restData(std::span<const CapturedPoint> points, std::span<const glm::vec3> masses,
                                       const gpu::FrameGpu& rootFrame);

// Frame of every mass of a chain, by projection transport from `rootFrame` (the rule the GPU uses).
std::vector<gpu::FrameGpu> chainFrames(std::span<const glm::vec3> masses, const gpu::FrameGpu& rootFrame);

// Control points from masses and detail vectors: mass + frame * detail.
std::vector<glm::vec3> reconstructControlPoints(std::span<const glm::vec3> masses,
                                                std::span<const gpu::MassRestGpu> rest,
                                                const gpu::FrameGpu& rootFrame);

} // namespace hs::compute
