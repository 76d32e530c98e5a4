// CPU twin of keyframe_interpolate.comp and keyframe_hybrid.comp; see KeyFrameReference.h.
#include "KeyFrameReference.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "CollisionReference.h"
#include "KeyFrameMotion.h"
// Only to place a moving root on the scalp: the patch is the kernel's geometry input, not the rule under test.
#include "ScalpPatch.h"

namespace hs::compute::reference {
namespace {

bool maskBit(std::uint32_t mask, std::uint32_t axis) { return ((mask >> axis) & 1u) != 0u; }

// a (1 - f) + b f: exactly a at f = 0 and exactly b at f = 1.
glm::vec3 blend(glm::vec3 a, glm::vec3 b, glm::vec3 f) { return a * (glm::vec3(1.0f) - f) + b * f; }

void requireInside(std::size_t end, std::size_t size, const char* what, std::size_t index) {
  if (end > size)
    throw std::invalid_argument(std::string("key-frame reference: ") + what + " " + std::to_string(index) +
                                " reaches element " + std::to_string(end) + " of " + std::to_string(size));
}

} // namespace

void interpolateKeyFrames(const ScalpPatch& patch, std::span<const gpu::KeyTransitionGpu> transitions,
                          std::span<const gpu::ControlPointGpu> keyNodes, std::uint32_t trackCount,
                          std::uint32_t transition, std::uint32_t nodesPerKey, float t, float seconds,
                          std::span<gpu::ControlPointGpu> controlPoints, std::span<gpu::WispGpu> wisps,
                          const HeadDistanceField* head, float margin) {
  requireInside(std::size_t{transition + 1} * trackCount, transitions.size(), "transition", transition);
  requireInside(std::size_t{transition + 2} * nodesPerKey, keyNodes.size(), "transition", transition);
  requireInside(trackCount, wisps.size(), "track count", trackCount);
  for (std::uint32_t track = 0; track < trackCount; ++track) {
    const gpu::KeyTransitionGpu& k = transitions[std::size_t{transition} * trackCount + track];
    requireInside(std::size_t{k.firstNode} + k.nodeCount, std::min<std::size_t>(nodesPerKey, controlPoints.size()),
                  "track", track);
    // Per axis: slow-in/slow-out only on the axes whose direction reverses at that key.
    const glm::vec3 f(keyEasedFraction(t, maskBit(k.easeStartMask, 0u), maskBit(k.easeEndMask, 0u)),
                      keyEasedFraction(t, maskBit(k.easeStartMask, 1u), maskBit(k.easeEndMask, 1u)),
                      keyEasedFraction(t, maskBit(k.easeStartMask, 2u), maskBit(k.easeEndMask, 2u)));
    // The root, closeness and fuzziness ease wherever any axis does.
    const float fRoot = keyEasedFraction(t, k.easeStartMask != 0u, k.easeEndMask != 0u);
    const glm::vec2 uvA(k.rootUV.x, k.rootUV.y);
    const glm::vec2 uvB(k.rootUV.z, k.rootUV.w);
    const glm::vec2 uv = uvA * (1.0f - fRoot) + uvB * fRoot;
    const bool rootMoves = uvA != uvB;
    wisps[track].rootUV = uv;
    // Widths follow the root's fraction; strands only one key draws grow or shrink by it.
    wisps[track].thicknessRoot = k.thickness.x + (k.thickness.z - k.thickness.x) * fRoot;
    wisps[track].thicknessTip = k.thickness.y + (k.thickness.w - k.thickness.y) * fRoot;
    const bool growing = k.strandsB > k.strandsA;
    wisps[track].partialFrom = k.strandsA == k.strandsB ? 0u : std::min(k.strandsA, k.strandsB);
    wisps[track].partialScale = growing ? fRoot : 1.0f - fRoot;
    // The strands' random streams: key A's seed and jitter, passing to key B's by the same fraction.
    wisps[track].keyed = 1u;
    wisps[track].seed = k.seedA;
    wisps[track].seedB = k.seedB;
    wisps[track].jitterA = k.jitterA;
    wisps[track].jitterB = k.jitterB;
    wisps[track].styleBlend = fRoot;
    const float fade = keyNoiseFade(t);
    const std::size_t baseA = std::size_t{transition} * nodesPerKey + k.firstNode;
    const std::size_t baseB = baseA + nodesPerKey;
    for (std::uint32_t j = 0; j < k.nodeCount; ++j) {
      const gpu::ControlPointGpu& a = keyNodes[baseA + j];
      const gpu::ControlPointGpu& b = keyNodes[baseB + j];
      glm::vec3 p = blend(glm::vec3(a.position), glm::vec3(b.position), f);
      // A moving root slides on the scalp instead of cutting through it.
      if (j == 0 && rootMoves) p = patch.position(uv);
      p += keyDragNoise(k.seed, track, a.position.w, seconds, k.noiseAmplitude) * fade;
      // Out of the head, but never further than both keys are (so each key plays back as it is).
      if (head && j > 0) {
        const float keys = headDistance(*head, glm::vec3(a.position)) * (1.0f - fRoot) +
                           headDistance(*head, glm::vec3(b.position)) * fRoot;
        p = headPushOutside(*head, p, std::min(margin, keys));
      }
      gpu::ControlPointGpu& c = controlPoints[std::size_t{k.firstNode} + j];
      c.position = glm::vec4(p, 1.0f);
      c.closeness = a.closeness * (1.0f - fRoot) + b.closeness * fRoot;
      c.fuzziness = a.fuzziness * (1.0f - fRoot) + b.fuzziness * fRoot;
      c.pad0 = 0.0f;
      c.pad1 = 0.0f;
    }
  }
}

void keyFrameTargets(std::span<const gpu::WispGpu> wisps, std::span<const gpu::ControlPointGpu> controlPoints,
                     std::span<const gpu::FrameGpu> rootFrames, std::span<gpu::MassGpu> masses,
                     std::span<gpu::MassRestGpu> rest) {
  requireInside(wisps.size(), rootFrames.size(), "wisp count", wisps.size());
  for (std::size_t w = 0; w < wisps.size(); ++w) {
    const std::size_t first = wisps[w].firstControlPoint;
    const std::size_t count = wisps[w].controlPointCount;
    requireInside(first + count, std::min({controlPoints.size(), masses.size(), rest.size()}), "wisp", w);
    const glm::vec3 tangent(rootFrames[w].tangent);
    const glm::vec3 normal(rootFrames[w].normal);
    const glm::vec3 binormal(rootFrames[w].binormal);
    const glm::vec3 root(controlPoints[first].position);
    masses[first].position = glm::vec4(root, 0.0f);
    masses[first].previous = glm::vec4(root, 0.0f);
    rest[first].target = glm::vec4(root, 0.0f);
    rest[first].restDirection = glm::vec4(0.0f);
    rest[first].detail = glm::vec4(0.0f);
    for (std::size_t j = 1; j < count; ++j) {
      const glm::vec3 p(controlPoints[first + j].position);
      const glm::vec3 d = p - glm::vec3(controlPoints[first + j - 1].position);
      const float length = glm::length(d);
      const glm::vec3 u = length > 1e-12f ? d / length : glm::vec3(0.0f);
      rest[first + j].target = glm::vec4(p, length);
      rest[first + j].restDirection =
          glm::vec4(glm::dot(u, tangent), glm::dot(u, normal), glm::dot(u, binormal), 0.0f);
      rest[first + j].detail = glm::vec4(0.0f);
    }
  }
}

} // namespace hs::compute::reference
