#include "StrandWidths.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "StrandLevels.h"

namespace hs::app {

void StrandWidths::setCompensation(std::optional<CompensationCurve> curve) {
  if (curve && (curve->levels.size() != curve->pixels.size() || curve->levels.size() != curve->reduced.size() ||
                !std::is_sorted(curve->levels.begin(), curve->levels.end())))
    throw std::invalid_argument("HairRenderer::setCompensation: expected a width and a size for each level, levels rising");
  mCompensation = curve && !curve->levels.empty() ? std::move(curve) : std::nullopt; // nothing measured: unmeasured
}

void StrandWidths::setForced(std::optional<float> pixels) {
  if (pixels && !(*pixels >= 1.0f))
    throw std::invalid_argument("HairRenderer::setStrandPixels: expected at least 1 pixel, got " + std::to_string(*pixels));
  mForced = pixels;
}

bool StrandWidths::reducedAt(float level) const {
  return mForced || (mCompensation && mCompensation->reducedAt(level));
}

float StrandWidths::scale(const compute::StrandLevels& levels, float level) {
  const std::uint32_t drawn = levels.drawnAt(level);
  return drawn > 0 ? static_cast<float>(levels.order.size()) / static_cast<float>(drawn) : 1.0f;
}

float StrandWidths::pixels(const compute::StrandLevels& levels, std::uint32_t strandsPerWisp, float level,
                           float pixelsPerUnit) const {
  if (level >= 1.0f) return 1.0f;
  if (mForced) return std::clamp(*mForced, 1.0f, mMaxPixels);
  if (mCompensation)
    return std::clamp(mCompensation->pixelsAt(level, pixelsPerUnit, strandsPerWisp), 1.0f, mMaxPixels);
  // Unmeasured: a pixel for each strand a strand stands for, so that the pixels the hair covers
  // stay, not only its alpha.
  return std::clamp(std::round(scale(levels, level)), 1.0f, std::min(kUnmeasuredMaxPixels, mMaxPixels));
}

float StrandWidths::linePixels(const compute::StrandLevels& levels, std::uint32_t strandsPerWisp, float level,
                               float pixelsPerUnit) const {
  if (!mWideLines) return 1.0f;
  return std::max(kFullDensityLinePixels, pixels(levels, strandsPerWisp, level, pixelsPerUnit));
}

} // namespace hs::app
