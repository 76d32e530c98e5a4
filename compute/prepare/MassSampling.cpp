// Mass sampling (§4.2.2). The round-by-round traversal of the paper has a closed form: each
// segment receives the whole rounds, and the partial last round stops after the first remainder
// segments from the root.
#include "MassSampling.h"

#include <limits>
#include <stdexcept>
#include <string>

namespace hs::compute {

std::vector<std::uint32_t> insertionsPerSegment(std::uint32_t shortNodes, std::uint32_t longNodes) {
  if (shortNodes == 0) throw std::invalid_argument("insertionsPerSegment: a strand needs at least 1 node");
  if (shortNodes > longNodes) {
    throw std::invalid_argument("insertionsPerSegment: the shorter strand has " + std::to_string(shortNodes) +
                                " nodes, more than the target " + std::to_string(longNodes));
  }
  const std::uint32_t segments = shortNodes - 1;
  if (segments == 0) return {};
  const std::uint32_t extra = longNodes - shortNodes;
  const std::uint32_t rounds = extra / segments;
  const std::uint32_t remainder = extra % segments;
  std::vector<std::uint32_t> insertions(segments, rounds);
  for (std::uint32_t j = 0; j < remainder; ++j) ++insertions[j];
  return insertions;
}

namespace {

glm::vec3 lerpNode(const glm::vec3& p, const glm::vec3& q, float f) { return p + (q - p) * f; }

CapturedPoint lerpNode(const CapturedPoint& p, const CapturedPoint& q, float f) {
  CapturedPoint r;
  r.position = p.position + (q.position - p.position) * f;
  r.closeness = p.closeness + (q.closeness - p.closeness) * f;
  r.fuzziness = p.fuzziness + (q.fuzziness - p.fuzziness) * f;
  return r;
}

template <typename Node>
std::vector<Node> resample(std::span<const Node> nodes, std::uint32_t targetNodes, const char* name) {
  if (nodes.empty()) throw std::invalid_argument(std::string(name) + ": the strand has no nodes");
  if (nodes.size() > std::numeric_limits<std::uint32_t>::max() || targetNodes < nodes.size()) {
    throw std::invalid_argument(std::string(name) + ": cannot resample " + std::to_string(nodes.size()) +
                                " nodes down to " + std::to_string(targetNodes));
  }
  const auto count = static_cast<std::uint32_t>(nodes.size());
  if (count == targetNodes) return {nodes.begin(), nodes.end()};
  if (count == 1) return std::vector<Node>(targetNodes, nodes[0]);

  const std::vector<std::uint32_t> insertions = insertionsPerSegment(count, targetNodes);
  std::vector<Node> out;
  out.reserve(targetNodes);
  for (std::uint32_t j = 0; j + 1 < count; ++j) {
    out.push_back(nodes[j]);
    const std::uint32_t k = insertions[j];
    for (std::uint32_t i = 1; i <= k; ++i) {
      out.push_back(lerpNode(nodes[j], nodes[j + 1], static_cast<float>(i) / static_cast<float>(k + 1)));
    }
  }
  out.push_back(nodes[count - 1]);
  return out;
}

} // namespace

std::vector<glm::vec3> resampleStrand(std::span<const glm::vec3> nodes, std::uint32_t targetNodes) {
  return resample(nodes, targetNodes, "resampleStrand");
}

std::vector<CapturedPoint> resampleWisp(std::span<const CapturedPoint> points, std::uint32_t targetNodes) {
  return resample(points, targetNodes, "resampleWisp");
}

} // namespace hs::compute
