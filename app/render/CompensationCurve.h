// The density compensation as a curve of widths by level: what DensityCalibration measures and
// HairRenderer draws.
#pragma once

#include <cstdint>
#include <vector>

namespace hs::app {

// The density compensation as measured for a hairstyle and a view (DensityCalibration): at each of
// `levels` (rising, in (0, 1)), the width at which the strands drawn cover what the whole
// hairstyle covers, in pixels of the whole picture where the view put `pixelsPerUnit` of them on a
// scene unit at the distance of its target, and whether the level is drawn reduced
// (HairRenderer::setReducedBelowFull) at that width.
struct CompensationCurve {
  std::vector<float> levels;
  std::vector<float> pixels;
  std::vector<bool> reduced;
  float pixelsPerUnit = 0.0f;
  // Whether `level` is drawn reduced: as the level measured at or below it is (the lowest, below
  // them all).
  bool reducedAt(float level) const;
  // The width at `level` in wisps of `strandsPerWisp` strands: between the levels measured, linear
  // in the logarithm of the strands a wisp draws (1 pixel at level 1); scaled from the measured
  // view's pixels per unit to `pixelsPerUnitNow` (0: as measured).
  float pixelsAt(float level, float pixelsPerUnitNow, std::uint32_t strandsPerWisp) const;
};

// The level to draw for `level` with `curve`: the highest of its levels at or below it (the lowest,
// below them all), where the widths hold the bound as measured; a level above them all as it is.
float measuredLevelFor(const CompensationCurve& curve, float level);

} // namespace hs::app
