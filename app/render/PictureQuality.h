// How close a picture of the hair is to a reference picture of the same frame: the hair's coverage
// (the pixels whose colour differs from the picture without hair) in each, and the mean colour
// difference over the hair's pixels. Held by bench beside every render row and by a test.
#pragma once

#include <cstdint>
#include <span>

namespace hs::app {

struct PictureQuality {
  double referenceCoverage = 0.0; // fraction of all pixels that are hair in the reference
  double coverage = 0.0;          // ... in the picture measured
  // coverage / referenceCoverage - 1 (0 when the reference has no hair and neither has the picture).
  double coverageError() const;
  // Mean over the pixels that are hair in either picture of the largest channel difference between
  // them, 0 (same colour) .. 1 (black against white).
  double meanColorDifference = 0.0;
};

// A pixel is hair where some channel differs from the bare picture by more than this (of 255):
// one step of 8-bit rounding is not hair.
inline constexpr int kHairPixelThreshold = 2;

// RGBA8 pictures of the same size (alpha ignored). Throws std::invalid_argument if the sizes differ
// or are not a whole number of pixels.
PictureQuality comparePictures(std::span<const std::uint8_t> bare, std::span<const std::uint8_t> reference,
                               std::span<const std::uint8_t> picture);

} // namespace hs::app
