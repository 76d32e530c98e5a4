// Greedy global closest-pair matching of wisp roots (§4.2.1). Hundreds of wisps per key give at
// most ~10^5 candidate pairs, so sorting them all is simpler and cheaper than anything cleverer.
#include "WispMatching.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace hs::compute {

namespace {

struct Candidate {
  float distanceSquared;
  std::uint32_t a;
  std::uint32_t b;
};

void checkRoots(std::span<const glm::vec2> roots, const char* key) {
  for (std::size_t i = 0; i < roots.size(); ++i) {
    if (!std::isfinite(roots[i].x) || !std::isfinite(roots[i].y)) {
      throw std::invalid_argument(std::string("matchWisps: key ") + key + " wisp " + std::to_string(i) +
                                  " has a non-finite root (u,v)");
    }
  }
}

} // namespace

std::vector<WispPair> matchWisps(std::span<const glm::vec2> rootsA, std::span<const glm::vec2> rootsB,
                                 float maxDistance) {
  if (!(maxDistance >= 0.0f)) {
    throw std::invalid_argument("matchWisps: maxDistance must be >= 0 (got " + std::to_string(maxDistance) +
                                ")");
  }
  if (rootsA.size() > std::numeric_limits<std::uint32_t>::max() ||
      rootsB.size() > std::numeric_limits<std::uint32_t>::max()) {
    throw std::invalid_argument("matchWisps: more wisps than 32-bit indices can name");
  }
  checkRoots(rootsA, "A");
  checkRoots(rootsB, "B");

  const float maxSquared = maxDistance * maxDistance; // infinity stays infinity
  std::vector<Candidate> candidates;
  candidates.reserve(rootsA.size() * rootsB.size());
  for (std::uint32_t a = 0; a < rootsA.size(); ++a) {
    for (std::uint32_t b = 0; b < rootsB.size(); ++b) {
      const glm::vec2 d = rootsA[a] - rootsB[b];
      const float d2 = glm::dot(d, d);
      if (d2 <= maxSquared) candidates.push_back({d2, a, b});
    }
  }
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& l, const Candidate& r) {
    if (l.distanceSquared != r.distanceSquared) return l.distanceSquared < r.distanceSquared;
    if (l.a != r.a) return l.a < r.a;
    return l.b < r.b;
  });

  std::vector<std::optional<std::uint32_t>> partnerOfA(rootsA.size());
  std::vector<bool> bTaken(rootsB.size(), false);
  std::size_t pairsLeft = std::min(rootsA.size(), rootsB.size());
  for (const Candidate& c : candidates) {
    if (pairsLeft == 0) break;
    if (partnerOfA[c.a] || bTaken[c.b]) continue;
    partnerOfA[c.a] = c.b;
    bTaken[c.b] = true;
    --pairsLeft;
  }

  std::vector<WispPair> pairs;
  pairs.reserve(rootsA.size() + rootsB.size());
  for (std::uint32_t a = 0; a < rootsA.size(); ++a) pairs.push_back({a, partnerOfA[a]});
  for (std::uint32_t b = 0; b < rootsB.size(); ++b) {
    if (!bTaken[b]) pairs.push_back({std::nullopt, b});
  }
  return pairs;
}

} // namespace hs::compute
