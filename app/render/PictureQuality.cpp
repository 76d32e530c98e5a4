#include "PictureQuality.h"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace hs::app {

namespace {

int largestChannelDifference(const std::uint8_t* a, const std::uint8_t* b) {
  int d = 0;
  for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int{a[c]} - int{b[c]}));
  return d;
}

} // namespace

double PictureQuality::coverageError() const {
  if (referenceCoverage > 0.0) return coverage / referenceCoverage - 1.0;
  return coverage > 0.0 ? 1.0 : 0.0;
}

PictureQuality comparePictures(std::span<const std::uint8_t> bare, std::span<const std::uint8_t> reference,
                               std::span<const std::uint8_t> picture) {
  if (bare.size() != reference.size() || bare.size() != picture.size() || bare.size() % 4 != 0)
    throw std::invalid_argument("comparePictures: pictures of " + std::to_string(bare.size()) + ", " +
                                std::to_string(reference.size()) + " and " + std::to_string(picture.size()) +
                                " bytes are not RGBA8 pictures of one size");
  const std::size_t pixels = bare.size() / 4;
  std::size_t referenceHair = 0, pictureHair = 0, eitherHair = 0;
  double difference = 0.0;
  for (std::size_t i = 0; i < pixels; ++i) {
    const std::uint8_t* b = bare.data() + 4 * i;
    const std::uint8_t* r = reference.data() + 4 * i;
    const std::uint8_t* p = picture.data() + 4 * i;
    const bool inReference = largestChannelDifference(b, r) > kHairPixelThreshold;
    const bool inPicture = largestChannelDifference(b, p) > kHairPixelThreshold;
    referenceHair += inReference;
    pictureHair += inPicture;
    if (inReference || inPicture) {
      ++eitherHair;
      difference += largestChannelDifference(r, p) / 255.0;
    }
  }
  PictureQuality q;
  if (pixels == 0) return q;
  q.referenceCoverage = static_cast<double>(referenceHair) / static_cast<double>(pixels);
  q.coverage = static_cast<double>(pictureHair) / static_cast<double>(pixels);
  q.meanColorDifference = eitherHair ? difference / static_cast<double>(eitherHair) : 0.0;
  return q;
}

} // namespace hs::app
