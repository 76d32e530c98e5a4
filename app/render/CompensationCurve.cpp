#include "CompensationCurve.h"

#include <algorithm>
#include <cmath>

#include "StrandLevels.h"

namespace hs::app {

bool CompensationCurve::reducedAt(float level) const {
  bool drawn = !reduced.empty() && reduced.front();
  for (std::size_t i = 0; i < levels.size() && i < reduced.size(); ++i)
    if (levels[i] <= level) drawn = reduced[i];
  return drawn;
}

float CompensationCurve::pixelsAt(float level, float pixelsPerUnitNow, std::uint32_t strandsPerWisp) const {
  if (levels.empty() || level >= 1.0f) return 1.0f;
  // Linear in the logarithm of the strands a wisp draws (which rises in whole strands, where the
  // level does not) between the levels measured, and from the highest to 1 pixel at full density;
  // held from a level drawn reduced to the next, drawn whole.
  const auto drawn = [&](float l) {
    return std::log2(static_cast<float>(std::max(compute::drawnInWisp(strandsPerWisp, l), 1u)));
  };
  const float x = drawn(level);
  float measured = pixels.front();
  for (std::size_t i = 0; i < levels.size(); ++i) {
    if (level < levels[i]) break;
    const bool last = i + 1 == levels.size();
    const float x0 = drawn(levels[i]), x1 = last ? drawn(1.0f) : drawn(levels[i + 1]);
    const bool sameSize = last || i + 1 >= reduced.size() || i >= reduced.size() || reduced[i + 1] == reduced[i];
    const float next = last ? 1.0f : (sameSize ? pixels[i + 1] : pixels[i]);
    const float t = x1 > x0 ? std::clamp((x - x0) / (x1 - x0), 0.0f, 1.0f) : 0.0f;
    measured = pixels[i] + t * (next - pixels[i]);
  }
  // The strands' spacing on screen grows with the view's scale.
  return pixelsPerUnit > 0.0f && pixelsPerUnitNow > 0.0f ? measured * pixelsPerUnitNow / pixelsPerUnit : measured;
}

float measuredLevelFor(const CompensationCurve& curve, float level) {
  if (curve.levels.empty() || level >= curve.levels.back()) return level;
  float drawn = curve.levels.front();
  for (float measured : curve.levels)
    if (measured <= level) drawn = measured;
  return drawn;
}

} // namespace hs::app
