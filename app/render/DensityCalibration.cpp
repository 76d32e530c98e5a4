#include "DensityCalibration.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "Context.h"
#include "PictureQuality.h"
#include "PreparedScene.h"
#include "RenderedFrame.h"

namespace hs::app {

CompensationMeasure::CompensationMeasure(const engine::Context& context, const compute::Mesh& head,
                                         std::span<const HairSource> hair, const HairRenderer& drawnLike,
                                         const compute::Camera& camera, const RenderStyle& style,
                                         std::optional<double> maxPictureMs)
    : mContext(context), mMaxPictureMs(maxPictureMs), mDrawnHead(head.simplified(HairRenderer::kMaxHeadTriangles)),
      mHair(hair.begin(), hair.end()),
      mTrial(context, mDrawnHead, hair, drawnLike.width(), drawnLike.height(), drawnLike.samples(), false,
             drawnLike.primitive()),
      mCamera(camera), mStyle(style), mReducing(drawnLike.reducedBelowFull()) {
  mTrial.setLineTolerance(drawnLike.lineTolerance());
  mTrial.setLineOcclusion(drawnLike.lineOcclusion());
  mTrial.shareHeadOccluder(drawnLike);
  mTrial.setReducedBelowFull(mReducing);
  mHi = mWidest = static_cast<int>(mTrial.maxStrandPixels());
}

double CompensationMeasure::coverageError(int pixels) {
  for (const auto& [tried, error] : mErrors)
    if (tried == pixels) return error;
  mTrial.setLevel(kCompensationLevels[mLevel]);
  mTrial.setStrandPixels(static_cast<float>(pixels));
  const auto start = std::chrono::steady_clock::now();
  mContext.submitAndWait([&](VkCommandBuffer cmd) { mTrial.record(cmd, mCamera, mStyle); });
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (mMaxPictureMs && ms > *mMaxPictureMs && !mCurve.levels.empty()) mTooSlow = true;
  const double error = comparePictures(mBarePicture, mReferencePicture, mTrial.readPixels()).coverageError();
  mErrors.emplace_back(pixels, error);
  return error;
}

void CompensationMeasure::drawReferencePart() {
  if (!mReference) {
    mReference.emplace(mContext, mDrawnHead, mHair, mTrial.width(), mTrial.height(), mTrial.samples(), false,
                       StrandPrimitive::Ribbon);
    mBarePicture = drawBarePicture(mContext, mDrawnHead, mTrial.width(), mTrial.height(), mTrial.samples(), mCamera,
                                   mStyle);
    if (mMaxPictureMs) return; // a step of its own: the renderers' pipelines are built in it
  }
  // Every wisp left, or as many as fit the picture time at the rate so far, at least one, and at
  // least a 16th of the render points (the first part that), so that the reference takes at most
  // 16 steps more than drawing it whole, however slow the machine.
  const std::size_t wisps = mReference->wispCount();
  std::size_t end = wisps;
  if (mMaxPictureMs) {
    std::uint64_t all = 0;
    for (std::size_t w = 0; w < wisps; ++w) all += mReference->wispRenderPoints(w);
    const double part = static_cast<double>(all) / kMostReferenceParts;
    const double budget = std::max(mReferencePointsPerMs * *mMaxPictureMs, part);
    double points = 0.0;
    for (end = mReferenceWisps; end < wisps; ++end) {
      points += static_cast<double>(mReference->wispRenderPoints(end));
      if (points > budget && end > mReferenceWisps) break;
    }
  }
  std::uint64_t points = 0;
  for (std::size_t w = mReferenceWisps; w < end; ++w) points += mReference->wispRenderPoints(w);
  const auto start = std::chrono::steady_clock::now();
  mContext.submitAndWait([&](VkCommandBuffer cmd) { mReference->recordWisps(cmd, mCamera, mStyle, mReferenceWisps, end); });
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (points > 0 && ms > 0.0) mReferencePointsPerMs = static_cast<double>(points) / ms;
  mReferenceWisps = end;
  if (end < wisps) return;
  mReferencePicture = mReference->readPixels();
  mReference.reset();
  mStarted = true;
  // Hair that covers nothing has nothing to measure.
  mDone = !(comparePictures(mBarePicture, mReferencePicture, mReferencePicture).referenceCoverage > 0.0);
}

bool CompensationMeasure::tried(int pixels) const {
  return std::any_of(mErrors.begin(), mErrors.end(), [&](const auto& e) { return e.first == pixels; });
}

void CompensationMeasure::step() {
  if (mDone) return;
  if (!mStarted) {
    drawReferencePart();
    return;
  }
  // The coverage grows with the width: the narrowest width that covers at least the whole
  // hairstyle (or the widest), then whichever of it and the one below comes closer. One picture a
  // step: a step that closes a level goes on to the next level's first picture.
  for (;;) {
    if (mTooSlow) { // the levels measured so far are the curve
      mDone = true;
      return;
    }
    if (mLo < mHi) {
      const int mid = (mLo + mHi) / 2;
      if (coverageError(mid) >= 0.0) mHi = mid;
      else mLo = mid + 1;
      return;
    }
    if (!tried(mLo)) {
      coverageError(mLo);
      return;
    }
    if (mLo > 1 && !tried(mLo - 1)) {
      coverageError(mLo - 1);
      return;
    }
    const int best = mLo > 1 && std::abs(coverageError(mLo - 1)) < std::abs(coverageError(mLo)) ? mLo - 1 : mLo;
    // Drawn reduced, a level holds only where the strands stay a few pixels wide and come close:
    // else the scaling up spreads them wider than any width can make up for. That level and every
    // level above it are measured again at the whole picture's size.
    if (mReducing && (best < kMinReducedPixels || std::abs(coverageError(best)) > kReducedError)) {
      mReducing = false;
      mTrial.setReducedBelowFull(false);
      mErrors.clear();
      mLo = 1;
      mHi = mWidest;
      continue;
    }
    mCurve.levels.push_back(kCompensationLevels[mLevel]);
    mCurve.pixels.push_back(static_cast<float>(best) / mTrial.drawnScale()); // in the whole picture's pixels
    mCurve.reduced.push_back(mReducing);
    mCurve.pixelsPerUnit = mTrial.pixelsPerUnit();
    mErrors.clear();
    mLo = 1;
    mHi = best; // a higher level needs no wider strands
    if (!mReducing) mWidest = best;
    if (++mLevel == kCompensationLevels.size()) {
      mDone = true;
      return;
    }
  }
}

const CompensationCurve& CompensationMeasure::curve() const {
  if (!mDone) throw std::logic_error("CompensationMeasure::curve: the measurement is not done");
  return mCurve;
}

CompensationCurve measureCompensation(RenderedFrame& frame, const compute::PreparedScene& prepared,
                                      const compute::Camera& camera, const RenderStyle& style,
                                      std::optional<double> maxPictureMs) {
  if (!frame.renderer()) throw std::logic_error("measureCompensation: the frame draws no picture");
  frame.formAllStrands();
  const std::vector<HairSource> hair = frame.hairSources();
  CompensationMeasure measure(frame.context(), prepared.head->mesh(), hair, *frame.renderer(), camera, style,
                              maxPictureMs);
  while (!measure.done()) measure.step();
  return measure.curve();
}

CompensationCurve measureCompensationAtRest(const engine::Context& context, compute::PreparedScene& prepared,
                                            const compute::Scene& scene, PictureOptions picture,
                                            const compute::Camera& camera, std::uint64_t maxBindingBytes,
                                            std::optional<double> maxPictureMs) {
  picture.lodStrands.reset();
  picture.showField = false;
  picture.keepBackground = false;
  RenderedFrame rest(context, prepared, scene, picture, false, maxBindingBytes);
  const RenderStyle style = styleOf(scene);
  rest.run(camera, style);
  return measureCompensation(rest, prepared, camera, style, maxPictureMs);
}

} // namespace hs::app
