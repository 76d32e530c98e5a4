// Deterministic hairstyles of any size, for benchmarks and scaling tests: the sketched skeletons of
// a base scene (the demo's, once captured), taken evenly, resampled to a chosen number of control
// points, with the strand count spread over them to reach a chosen total. Everything else of the
// base scene (head, physics, force strokes, render settings) is kept.
#pragma once

#include <cstdint>
#include <span>

#include "Scene.h"
#include "StrokeCapture.h"

namespace hs::compute {

struct SyntheticSpec {
  std::uint32_t wisps = 150;         // skeletons, taken evenly from the sketch (repeated past its size)
  std::uint64_t strands = 15000;     // over all wisps, skeletons included
  std::uint32_t pointsPerStrand = 0; // control points of every strand; 0 keeps the sketch's own
};

// Throws std::invalid_argument naming the field for 0 wisps, an empty sketch, fewer strands than
// wisps, more than kMaxStrandsPerWisp per wisp or kMaxSceneStrands in all, or points per strand
// outside [2, kMaxControlPoints].
Scene makeSyntheticScene(const Scene& base, std::span<const CapturedWisp> sketch, const SyntheticSpec& spec);

// `points` resampled to `count` points evenly spaced along their length (style interpolated),
// first and last kept.
std::vector<CapturedPoint> resampleSkeleton(std::span<const CapturedPoint> points, std::uint32_t count);

} // namespace hs::compute
