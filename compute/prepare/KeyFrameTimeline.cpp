// Tracks, resampled key nodes and per-transition data of a key-frame timeline; see KeyFrameTimeline.h.
#include "KeyFrameTimeline.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "KeyFrameEasing.h"
#include "MassSampling.h"
#include "WispMatching.h"

namespace hs::compute {
namespace {

constexpr std::uint32_t kAllAxes = 7u;

std::uint32_t axisMask(glm::bvec3 axes) {
  return (axes.x ? 1u : 0u) | (axes.y ? 2u : 0u) | (axes.z ? 4u : 0u);
}

std::vector<KeyFrameTrack> followTracks(std::span<const std::vector<KeyedWisp>> keys, float matchDistance) {
  std::vector<KeyFrameTrack> tracks;
  std::vector<std::uint32_t> trackOf(keys[0].size());
  for (std::uint32_t w = 0; w < keys[0].size(); ++w) {
    trackOf[w] = static_cast<std::uint32_t>(tracks.size());
    tracks.push_back({0, 0, {w}, 0});
  }
  for (std::uint32_t k = 0; k + 1 < keys.size(); ++k) {
    std::vector<glm::vec2> rootsA, rootsB;
    for (const KeyedWisp& w : keys[k]) rootsA.push_back(w.wisp.rootUV);
    for (const KeyedWisp& w : keys[k + 1]) rootsB.push_back(w.wisp.rootUV);
    std::vector<std::uint32_t> next(keys[k + 1].size());
    for (const WispPair& pair : matchWisps(rootsA, rootsB, matchDistance)) {
      if (!pair.b) continue; // shrinks into its root: the track ends at key k
      std::uint32_t track;
      if (pair.a) {
        track = trackOf[*pair.a];
      } else { // grows out of its root: a new track
        track = static_cast<std::uint32_t>(tracks.size());
        tracks.push_back({k + 1, k + 1, {}, 0});
      }
      tracks[track].lastKey = k + 1;
      tracks[track].wisps.push_back(*pair.b);
      next[*pair.b] = track;
    }
    trackOf = std::move(next);
  }
  for (KeyFrameTrack& t : tracks)
    for (std::uint32_t i = 0; i < t.wisps.size(); ++i)
      t.nodeCount = std::max(t.nodeCount,
                             static_cast<std::uint32_t>(keys[t.firstKey + i][t.wisps[i]].wisp.points.size()));
  return tracks;
}

// The track's points at key `key`: its wisp there resampled to nodeCount, or collapsed onto the
// root of its nearest wisp outside its keys.
std::vector<CapturedPoint> trackPoints(const KeyFrameTrack& track, std::span<const std::vector<KeyedWisp>> keys,
                                       std::uint32_t key, glm::vec2& rootUV) {
  const bool before = key < track.firstKey;
  const bool alive = !before && key <= track.lastKey;
  const std::uint32_t nearest = alive ? key : (before ? track.firstKey : track.lastKey);
  const CapturedWisp& wisp = keys[nearest][track.wisps[nearest - track.firstKey]].wisp;
  rootUV = wisp.rootUV;
  if (alive) return resampleWisp(wisp.points, track.nodeCount);
  CapturedPoint root = wisp.points.front();
  root.fuzziness = 0.0f;
  return std::vector<CapturedPoint>(track.nodeCount, root);
}

// The style a track draws at key `key`: its wisp's there, or its nearest wisp's outside its keys
// (collapsed then, so only its count and widths matter, and they do not change on the way).
const WispStyle& trackStyle(const KeyFrameTrack& track, std::span<const std::vector<KeyedWisp>> keys, std::uint32_t key) {
  const std::uint32_t nearest = std::clamp(key, track.firstKey, track.lastKey);
  return keys[nearest][track.wisps[nearest - track.firstKey]].style;
}

} // namespace

KeyFrameTimeline::Position KeyFrameTimeline::at(std::uint64_t frame) const {
  const std::uint32_t last = transitionCount() - 1;
  if (frame >= keyStarts.back()) return {last, 1.0f};
  const auto next = std::upper_bound(keyStarts.begin(), keyStarts.end(), frame);
  const auto transition = static_cast<std::uint32_t>(next - keyStarts.begin() - 1);
  const std::uint64_t start = keyStarts[transition];
  const std::uint64_t length = keyStarts[transition + 1] - start;
  return {transition, static_cast<float>(static_cast<double>(frame - start) / static_cast<double>(length))};
}

std::span<const gpu::ControlPointGpu> KeyFrameTimeline::nodes(std::uint32_t key, std::uint32_t track) const {
  const gpu::KeyTransitionGpu& k = transitions[track]; // firstNode and nodeCount are the same in every transition
  return std::span(keyNodes).subspan(std::size_t{key} * nodesPerKey + k.firstNode, k.nodeCount);
}

KeyFrameSetup buildKeyFrameTimeline(std::span<const std::vector<KeyedWisp>> keys,
                                    std::span<const std::uint32_t> inbetweens, float dragNoise,
                                    std::uint32_t seed, float matchDistance, const FormationSettings& settings) {
  if (keys.size() < 2)
    throw std::invalid_argument("key frames: expected at least 2 keys, got " + std::to_string(keys.size()));
  if (inbetweens.size() != keys.size() - 1)
    throw std::invalid_argument("key frames: expected " + std::to_string(keys.size() - 1) +
                                " in-between counts, got " + std::to_string(inbetweens.size()));
  for (std::size_t k = 0; k < keys.size(); ++k)
    if (keys[k].empty()) throw std::invalid_argument("key frames: key " + std::to_string(k) + " has no wisps");
  for (std::size_t k = 0; k < inbetweens.size(); ++k)
    if (inbetweens[k] == 0)
      throw std::invalid_argument("key frames: key " + std::to_string(k + 1) + ": expected at least 1 in-between frame");

  KeyFrameSetup setup;
  KeyFrameTimeline& timeline = setup.timeline;
  timeline.tracks = followTracks(keys, matchDistance);
  const auto keyCount = static_cast<std::uint32_t>(keys.size());
  const std::uint32_t trackCount = timeline.trackCount();

  // Every track's points and root at every key.
  std::vector<std::vector<CapturedPoint>> points(std::size_t{keyCount} * trackCount);
  std::vector<glm::vec2> roots(points.size());
  for (std::uint32_t k = 0; k < keyCount; ++k)
    for (std::uint32_t t = 0; t < trackCount; ++t)
      points[std::size_t{k} * trackCount + t] = trackPoints(timeline.tracks[t], keys, k, roots[std::size_t{k} * trackCount + t]);

  // The hair shows every track as it is at key 0, with the style of its first wisp and as many
  // strands as any of its keys draws (the key-frame kernel collapses those a key does not draw).
  std::vector<WispInput> inputs;
  setup.restWisps.reserve(trackCount);
  for (std::uint32_t t = 0; t < trackCount; ++t) {
    CapturedWisp rest;
    rest.rootUV = roots[t];
    rest.points = points[t];
    setup.restWisps.push_back(std::move(rest));
  }
  for (std::uint32_t t = 0; t < trackCount; ++t) {
    const KeyFrameTrack& track = timeline.tracks[t];
    WispStyle style = keys[track.firstKey][track.wisps.front()].style;
    for (std::uint32_t k = track.firstKey; k <= track.lastKey; ++k)
      style.strandCount = std::max(style.strandCount, trackStyle(track, keys, k).strandCount);
    inputs.push_back({&setup.restWisps[t], style});
  }
  setup.layout = buildHairLayout(inputs, settings);
  timeline.nodesPerKey = static_cast<std::uint32_t>(setup.layout.controlPoints.size());

  timeline.keyNodes.resize(std::size_t{keyCount} * timeline.nodesPerKey);
  for (std::uint32_t k = 0; k < keyCount; ++k)
    for (std::uint32_t t = 0; t < trackCount; ++t) {
      const std::vector<CapturedPoint>& p = points[std::size_t{k} * trackCount + t];
      const std::size_t base = std::size_t{k} * timeline.nodesPerKey + setup.layout.wisps[t].firstControlPoint;
      for (std::size_t j = 0; j < p.size(); ++j) {
        const float along = p.size() > 1 ? static_cast<float>(j) / static_cast<float>(p.size() - 1) : 0.0f;
        gpu::ControlPointGpu& node = timeline.keyNodes[base + j];
        node.position = glm::vec4(p[j].position, along);
        node.closeness = p[j].closeness;
        node.fuzziness = p[j].fuzziness;
      }
    }

  // Slow-in/slow-out at a key where a track's mean motion reverses along an axis; the first and
  // last keys count as reversals on every axis, so the hair starts from and comes to rest.
  const auto positions = [&](std::uint32_t k, std::uint32_t t) {
    std::vector<glm::vec3> out;
    for (const CapturedPoint& p : points[std::size_t{k} * trackCount + t]) out.push_back(p.position);
    return out;
  };
  std::vector<std::uint32_t> reverses(std::size_t{keyCount} * trackCount, kAllAxes);
  for (std::uint32_t k = 1; k + 1 < keyCount; ++k)
    for (std::uint32_t t = 0; t < trackCount; ++t)
      reverses[std::size_t{k} * trackCount + t] =
          axisMask(directionReverses(positions(k - 1, t), positions(k, t), positions(k + 1, t)));

  timeline.transitions.reserve(std::size_t{keyCount - 1} * trackCount);
  for (std::uint32_t k = 0; k + 1 < keyCount; ++k)
    for (std::uint32_t t = 0; t < trackCount; ++t) {
      gpu::KeyTransitionGpu transition{};
      transition.firstNode = setup.layout.wisps[t].firstControlPoint;
      transition.nodeCount = setup.layout.wisps[t].controlPointCount;
      transition.easeStartMask = reverses[std::size_t{k} * trackCount + t];
      transition.easeEndMask = reverses[std::size_t{k + 1} * trackCount + t];
      transition.seed = seed;
      transition.noiseAmplitude = dragNoise;
      const glm::vec2 a = roots[std::size_t{k} * trackCount + t];
      const glm::vec2 b = roots[std::size_t{k + 1} * trackCount + t];
      transition.rootUV = glm::vec4(a, b);
      const WispStyle& styleA = trackStyle(timeline.tracks[t], keys, k);
      const WispStyle& styleB = trackStyle(timeline.tracks[t], keys, k + 1);
      transition.strandsA = styleA.strandCount;
      transition.strandsB = styleB.strandCount;
      transition.thickness = glm::vec4(styleA.thicknessRoot, styleA.thicknessTip, styleB.thicknessRoot, styleB.thicknessTip);
      transition.seedA = styleA.seed;
      transition.seedB = styleB.seed;
      transition.jitterA = styleA.thicknessJitter;
      transition.jitterB = styleB.thicknessJitter;
      timeline.transitions.push_back(transition);
    }

  timeline.keyStarts.push_back(0);
  for (std::uint32_t n : inbetweens) timeline.keyStarts.push_back(timeline.keyStarts.back() + n + 1);
  return setup;
}

} // namespace hs::compute
