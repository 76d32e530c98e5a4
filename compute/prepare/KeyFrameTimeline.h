// The key-frame timeline on the host (§4.2): the wisps of every key followed from key to key as
// tracks, every track's nodes at every key resampled to one count, and the per-transition data the
// interpolation kernel reads. Built once when a scene is prepared; nothing here runs per frame.
//
// A track is a wisp followed over consecutive keys by wispMatching (closest root in (u,v)). It
// starts at the first key (or when a wisp of a later key has no partner in the key before: it grows
// out of its root) and ends at the last key (or when it has no partner in the next key: it shrinks
// into its root). Outside its keys a track is collapsed: every node at its root, closeness that of
// its root, fuzziness 0, so its strands are points on the scalp and draw nothing. Every key's wisp
// of a track is resampled (MassSampling) to the track's largest node count, which is the paper's
// pairwise rule for a track of two keys and keeps one layout for the whole timeline.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "HairLayout.h"
#include "StrokeCapture.h"
#include "keyframe_shared.h"

namespace hs::compute {

struct KeyedWisp {
  CapturedWisp wisp;
  WispStyle style;
};

struct KeyFrameTrack {
  std::uint32_t firstKey = 0;
  std::uint32_t lastKey = 0;
  std::vector<std::uint32_t> wisps; // the track's wisp in keys firstKey .. lastKey
  std::uint32_t nodeCount = 0;
};

struct KeyFrameTimeline {
  std::vector<KeyFrameTrack> tracks;
  std::vector<std::uint64_t> keyStarts;           // the timeline frame each key lands on
  std::uint32_t nodesPerKey = 0;                  // nodes of one key = skeleton control points of the hair
  std::vector<gpu::ControlPointGpu> keyNodes;     // keyCount * nodesPerKey; position.w = along in [0,1]
  std::vector<gpu::KeyTransitionGpu> transitions; // transitionCount * trackCount

  std::uint32_t keyCount() const { return static_cast<std::uint32_t>(keyStarts.size()); }
  std::uint32_t trackCount() const { return static_cast<std::uint32_t>(tracks.size()); }
  std::uint32_t transitionCount() const { return keyCount() - 1; }
  // Frames of a full playback: key 0 at frame 0 to the last key at frameCount() - 1.
  std::uint64_t frameCount() const { return keyStarts.back() + 1; }

  struct Position {
    std::uint32_t transition = 0; // key A of the transition
    float t = 0.0f;               // 0 = key A, 1 = key B
  };
  // Where `frame` falls; a key's own frame is t = 0 of the transition leaving it (the last key:
  // t = 1 of the last transition), and frames past the end stay on the last key.
  Position at(std::uint64_t frame) const;
  // The nodes of track `track` at key `key` (tests and tools).
  std::span<const gpu::ControlPointGpu> nodes(std::uint32_t key, std::uint32_t track) const;
};

struct KeyFrameSetup {
  KeyFrameTimeline timeline;
  std::vector<CapturedWisp> restWisps; // per track: its state at key 0, what the hair shows at rest
  HairLayout layout;                   // the hair of the whole timeline: one wisp per track
};

// `keys`: the captured wisps of every key (at least 2 keys, none empty); `inbetweens[k]`: n_ib of
// the transition from key k to key k + 1; wisps whose roots are more than `matchDistance` apart in
// (u,v) are not matched. A track's layout has as many strands as any of its keys draws; each
// transition carries both keys' strand counts, widths, seeds and thickness jitters (the strands
// only one key draws grow out of or shrink into their roots; the strands' random streams blend).
// Throws std::invalid_argument naming the key for an empty key or a count mismatch, and
// LayoutError (from buildHairLayout) naming the track.
KeyFrameSetup buildKeyFrameTimeline(std::span<const std::vector<KeyedWisp>> keys,
                                    std::span<const std::uint32_t> inbetweens, float dragNoise,
                                    std::uint32_t seed, float matchDistance, const FormationSettings& settings);

} // namespace hs::compute
