// How wide strands are drawn at a level of detail (compute::StrandLevels): the density
// compensation's widths, so that fewer strands cover what the whole hairstyle covers (measured by
// DensityCalibration, forced for its trials, or a pixel for each strand a strand stands for), the
// factor on a ribbon's own width, and the width a line is drawn at.
#pragma once

#include <cstdint>
#include <optional>

#include "CompensationCurve.h"

namespace hs::compute {
struct StrandLevels;
}

namespace hs::app {

// A one-pixel line fills one pixel per step along its major axis, |cos| of a unit length at an
// angle to that axis, where a ribbon a pixel wide fills a pixel per unit length: averaged over
// every direction, (2 sqrt 2 / pi) = 0.90 of the ribbon's pixels. Where the device draws wide lines,
// lines at full density are drawn pi / (2 sqrt 2) pixels wide, each column that much across, so
// that on average they fill what the ribbons do (their alpha stays a one-pixel line's), and no
// line below it is drawn narrower. Measured on the Table 1 hairstyles: 3.1-5.2 % short of the
// ribbons' coverage at 1 pixel, 1.9-3.5 % at this width (docs/performance.md).
inline constexpr float kFullDensityLinePixels = 1.1107207f;

class StrandWidths {
public:
  // The widest any strand is drawn, pixels (lines: at most the device's widest line).
  static constexpr float kMaxPixels = 64.0f;
  // The widest the compensation draws a strand unmeasured, pixels: below a quarter of the strands
  // the hair covers less than the whole hairstyle rather than drawing wide bands past the wisps'
  // edges. A measured compensation draws as wide as it found right.
  static constexpr float kUnmeasuredMaxPixels = 4.0f;

  // `maxPixels`: the widest a strand may be drawn; `wideLines`: whether lines may be drawn wider
  // than a pixel.
  StrandWidths(float maxPixels, bool wideLines) : mMaxPixels(maxPixels), mWideLines(wideLines) {}

  // The compensation measured for this hairstyle (none, or a curve of no levels: unmeasured).
  // Throws std::invalid_argument for a curve whose levels and widths do not pair up or whose
  // levels do not rise.
  void setCompensation(std::optional<CompensationCurve> curve);
  const std::optional<CompensationCurve>& compensation() const { return mCompensation; }
  // Every strand `pixels` wide below full density whatever the level (none: the compensation).
  // Throws std::invalid_argument below 1 pixel.
  void setForced(std::optional<float> pixels);
  float maxPixels() const { return mMaxPixels; }
  // Whether a picture at `level` below full density is drawn reduced: while the width is forced,
  // or where the compensation measured it so (CompensationCurve::reducedAt).
  bool reducedAt(float level) const;

  // The factor on the strands' width when `level` draws fewer of `levels`' strands: the strands
  // each drawn strand stands for.
  static float scale(const compute::StrandLevels& levels, float level);
  // The pixels across a strand at `level` in wisps of `strandsPerWisp` strands, seen at
  // `pixelsPerUnit` (HairDrawPush::minPixels, over which its alpha is spread): 1 at full density;
  // forced; measured; or, unmeasured, a pixel for each strand it stands for, up to 4.
  float pixels(const compute::StrandLevels& levels, std::uint32_t strandsPerWisp, float level,
               float pixelsPerUnit) const;
  // The width a line is drawn at: pixels(), no narrower than a line at full density
  // (kFullDensityLinePixels), so that the width runs down to full density's as the level rises to
  // it; 1 without wide lines.
  float linePixels(const compute::StrandLevels& levels, std::uint32_t strandsPerWisp, float level,
                   float pixelsPerUnit) const;

private:
  float mMaxPixels;
  bool mWideLines;
  std::optional<CompensationCurve> mCompensation;
  std::optional<float> mForced;
};

} // namespace hs::app
