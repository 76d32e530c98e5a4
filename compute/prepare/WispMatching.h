// Wisp matching between two consecutive key frames (§4.2.1): each wisp of key A is paired with the
// wisp of key B whose root is closest in the scalp patch's (u,v) space, so that a wisp above the
// right ear goes to the wisp above the right ear whatever order the keys store their wisps in.
// Pure host code; the pairs drive mass sampling and the interpolation kernel.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include <glm/glm.hpp>

namespace hs::compute {

// One wisp's fate over a transition. Both set: wisp a of key A becomes wisp b of key B.
// Only a: the wisp has no partner in B and shrinks into its root (every node moves to the root).
// Only b: the wisp is new in B and grows out of its root (every node starts at the root).
struct WispPair {
  std::optional<std::uint32_t> a;
  std::optional<std::uint32_t> b;
};

// One-to-one matching by root distance in (u,v), 2D Euclidean. Greedy on the global order: the
// closest unpaired (a, b) pair is paired first, then the closest of the rest, and so on; equal
// distances (compared exactly, as squared float distances) go to the lower a, then the lower b, so
// the result never depends on anything but the two lists. Pairs further apart than maxDistance
// are not made (both wisps stay unpaired); the default pairs as many as the smaller key holds.
//
// Result order: one entry per wisp of A in index order (paired or a-only), then the b-only wisps
// in index order. Throws std::invalid_argument for a non-finite root (naming the key and index)
// or a negative or NaN maxDistance.
std::vector<WispPair> matchWisps(std::span<const glm::vec2> rootsA, std::span<const glm::vec2> rootsB,
                                 float maxDistance = std::numeric_limits<float>::infinity());

} // namespace hs::compute
