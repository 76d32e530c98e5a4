// PictureQuality on pictures whose answers are known by hand (no device needed; it lives with the
// renderer it measures).
#include <gtest/gtest.h>

#include "PictureQuality.h"

namespace {

std::vector<std::uint8_t> picture(std::size_t pixels, std::uint8_t value) {
  std::vector<std::uint8_t> p(4 * pixels, value);
  for (std::size_t i = 3; i < p.size(); i += 4) p[i] = 255;
  return p;
}

void paint(std::vector<std::uint8_t>& p, std::size_t pixel, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  p[4 * pixel] = r;
  p[4 * pixel + 1] = g;
  p[4 * pixel + 2] = b;
}

TEST(PictureQuality, CoverageAndColourDifferenceOfKnownPictures) {
  const auto bare = picture(100, 200);
  auto reference = bare, candidate = bare;
  for (std::size_t i = 0; i < 20; ++i) paint(reference, i, 50, 40, 30);          // 20 hair pixels
  for (std::size_t i = 0; i < 10; ++i) paint(candidate, i, 50, 40, 30);          // 10 the same
  for (std::size_t i = 10; i < 22; ++i) paint(candidate, i, 101, 40, 30);        // 12 another red
  paint(candidate, 50, 202, 198, 200);                                           // rounding, not hair
  const hs::app::PictureQuality q = hs::app::comparePictures(bare, reference, candidate);
  EXPECT_DOUBLE_EQ(q.referenceCoverage, 0.20);
  EXPECT_DOUBLE_EQ(q.coverage, 0.22);
  EXPECT_NEAR(q.coverageError(), 0.1, 1e-12);
  // Over the 22 hair pixels: 10..19 differ by 51 (in red), 20 and 21 by 170 (the bare 200 against
  // the candidate's blue 30), 0..9 not at all.
  EXPECT_NEAR(q.meanColorDifference, (10 * 51.0 + 2 * 170.0) / 255.0 / 22.0, 1e-12);
  EXPECT_DOUBLE_EQ(hs::app::comparePictures(bare, reference, reference).meanColorDifference, 0.0);
}

TEST(PictureQuality, PicturesOfDifferentSizesAreRefused) {
  EXPECT_THROW(hs::app::comparePictures(picture(10, 0), picture(10, 0), picture(11, 0)), std::invalid_argument);
  EXPECT_THROW(hs::app::comparePictures(std::vector<std::uint8_t>(6), std::vector<std::uint8_t>(6),
                                        std::vector<std::uint8_t>(6)),
               std::invalid_argument);
}

} // namespace
