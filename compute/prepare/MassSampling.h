// Mass sampling between two matched wisps (§4.2.2, Fig. 8): the strand with fewer nodes gets new
// nodes on the lines between its old ones until both counts match, so every node has a partner to
// travel to and the shorter strand's shape does not change. Pure host code.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "StrokeCapture.h"

namespace hs::compute {

// How many nodes each of the shortNodes-1 segments of the shorter strand receives so that it has
// longNodes nodes: the paper's traversal from the root (segment 0) to the tip, one node per segment
// per round, until the counts match. The first (longNodes - shortNodes) % (shortNodes - 1)
// segments from the root get one more than the rest: 6 -> 12 gives 2,1,1,1,1.
// shortNodes == 1 has no segments and returns an empty vector (resampleStrand() repeats that
// single node). Throws std::invalid_argument for shortNodes == 0 or shortNodes > longNodes.
std::vector<std::uint32_t> insertionsPerSegment(std::uint32_t shortNodes, std::uint32_t longNodes);

// The strand with targetNodes nodes: every original node is kept bit for bit (original node i
// lands at index i + insertions before it), and segment j's k new nodes lie evenly on the straight
// line between its two old nodes, at fractions 1/(k+1) .. k/(k+1). targetNodes == nodes.size()
// returns the strand unchanged. A single node becomes targetNodes copies of itself (a wisp that
// grows out of its root starts that way). Throws std::invalid_argument for an empty strand or
// targetNodes < nodes.size().
std::vector<glm::vec3> resampleStrand(std::span<const glm::vec3> nodes, std::uint32_t targetNodes);

// The same for captured points, with closeness and fuzziness interpolated linearly like the
// position, so the style along the wisp is unchanged too.
std::vector<CapturedPoint> resampleWisp(std::span<const CapturedPoint> points, std::uint32_t targetNodes);

} // namespace hs::compute
