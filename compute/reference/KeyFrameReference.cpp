// CPU twin of keyframe_interpolate.comp; see KeyFrameReference.h.
#include "KeyFrameReference.h"

#include <cstdint>
#include <stdexcept>
#include <string>

#include "DragNoise.h"
#include "KeyFrameEasing.h"

namespace hs::compute::reference {
namespace {

glm::bvec3 axisMask(std::uint32_t mask) {
  return {(mask & 1u) != 0u, (mask & 2u) != 0u, (mask & 4u) != 0u};
}

} // namespace

void interpolateKeyFrames(std::span<const gpu::KeyTransitionGpu> transitions, std::span<const glm::vec4> from,
                          std::span<const glm::vec4> to, float t, float seconds, std::span<glm::vec4> out) {
  if (to.size() != from.size() || out.size() != from.size())
    throw std::invalid_argument("interpolateKeyFrames: from, to and out must have the same node count (got " +
                                std::to_string(from.size()) + ", " + std::to_string(to.size()) + ", " +
                                std::to_string(out.size()) + ")");
  const float fade = keyFade(t);
  for (std::size_t w = 0; w < transitions.size(); ++w) {
    const gpu::KeyTransitionGpu& k = transitions[w];
    if (std::size_t{k.firstNode} + k.nodeCount > from.size())
      throw std::invalid_argument("interpolateKeyFrames: transition " + std::to_string(w) + " covers nodes " +
                                  std::to_string(k.firstNode) + " .. +" + std::to_string(k.nodeCount) +
                                  ", beyond the " + std::to_string(from.size()) + " nodes");
    const glm::vec3 f = easedFractions(t, axisMask(k.easeStartMask), axisMask(k.easeEndMask));
    const auto wisp = static_cast<std::uint32_t>(w);
    for (std::uint32_t j = 0; j < k.nodeCount; ++j) {
      const std::size_t node = std::size_t{k.firstNode} + j;
      const glm::vec4 a = from[node];
      const glm::vec3 b(to[node]);
      glm::vec3 p = glm::vec3(a) + (b - glm::vec3(a)) * f;
      p += dragNoise(k.seed, wisp, a.w, seconds, k.noiseAmplitude) * fade;
      out[node] = glm::vec4(p, a.w);
    }
  }
}

} // namespace hs::compute::reference
