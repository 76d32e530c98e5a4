// The density compensation measured: how wide each strand must be drawn, when fewer than all are,
// for the hair to cover what the whole hairstyle covers. The width that does it depends on the
// hairstyle (how much its wisps overlap on screen, how thin they are) more than any estimate from
// its wisps' size holds to within the quality bound (docs/performance.md, "Density compensation"),
// so it is found by drawing: at each of a few levels, a bisection over the width between pictures
// of the hairstyle at that level and the whole hairstyle's ribbons.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "HairRenderer.h"
#include "RenderedFrame.h"

namespace hs::compute {
struct PreparedScene;
}

namespace hs::app {

// The levels measured: every half octave from the frame budget's lowest (FrameBudget::kLowest) to
// a half; above it the widths run down to a pixel at full density (CompensationCurve::pixelsAt).
// The strands a wisp draws rise in whole strands, and the coverage with them unevenly: measured
// an octave apart, the widths between the levels measured came out up to 7 % off the bound.
inline constexpr std::array<float, 11> kCompensationLevels{0.015625f, 0.0220971f, 0.03125f, 0.0441942f,
                                                           0.0625f,   0.0883883f, 0.125f,   0.176777f,
                                                           0.25f,     0.353553f,  0.5f};

// The measurement, a picture at a time (a window takes a step in each frame that draws nothing
// else, and makes it in a frame of its own): the bare head's and the ribbons' pictures first (the
// ribbons a part a step when `maxPictureMs` is given: as many wisps as fit it at the rate the parts
// before drew, and at least a 16th of them), then one width tried at one level per step, each
// level's width found by bisection, no wider than the level below it needed. For a renderer that
// draws reduced below full density (HairRenderer::setReducedBelowFull) the levels
// are tried reduced first, up to the first that does not hold there, and from it at the whole
// size. Draws into pictures of its own, from `hair` as formed when each step runs: every strand
// formed, the hairstyle at rest (RenderedFrame::formAllStrands), the buffers kept alive until it
// is done.
class CompensationMeasure {
public:
  // With `maxPictureMs`, the measurement ends at the first level whose picture took longer (the
  // levels above it draw widths run down from the last measured): a window's idle frames stay
  // short on a hairstyle whose higher levels it could not draw while moving anyway.
  CompensationMeasure(const engine::Context& context, const compute::Mesh& head, std::span<const HairSource> hair,
                      const HairRenderer& drawnLike, const compute::Camera& camera, const RenderStyle& style,
                      std::optional<double> maxPictureMs = std::nullopt);

  bool done() const { return mDone; }
  void step();
  // The width at each of kCompensationLevels whose coverage came closest to the whole hairstyle's
  // ribbons', and whether the level is drawn reduced (empty for hair that covers nothing). Throws
  // std::logic_error before done().
  const CompensationCurve& curve() const;

private:
  // The reference pictures, a part a step: the bare head's and the ribbons' first wisps, then the
  // ribbons' next (HairRenderer::recordWisps); the ribbons' picture read once its last wisp is drawn.
  void drawReferencePart();
  // The coverage error of the hair at level kCompensationLevels[mLevel], every strand `pixels` wide
  // (drawn reduced while mReducing): tried once, remembered for the level.
  double coverageError(int pixels);
  bool tried(int pixels) const;

  // Drawn reduced, the narrowest width (reduced pixels) and the largest coverage error a level may
  // be measured at and still be drawn reduced.
  static constexpr int kMinReducedPixels = 3;
  static constexpr double kReducedError = 0.025;
  // The ribbons' reference is drawn in at most about this many parts.
  static constexpr double kMostReferenceParts = 16.0;

  const engine::Context& mContext;
  std::optional<double> mMaxPictureMs;
  compute::Mesh mDrawnHead; // the head as the renderers draw it, simplified once for all of them
  std::vector<HairSource> mHair;
  HairRenderer mTrial;
  compute::Camera mCamera;
  RenderStyle mStyle;
  std::vector<std::uint8_t> mBarePicture, mReferencePicture;
  std::optional<HairRenderer> mReference; // the ribbons' picture while its parts are drawn
  std::size_t mReferenceWisps = 0;        // the wisps drawn in it so far
  double mReferencePointsPerMs = 0.0;     // the rate its parts drew render points at
  bool mStarted = false, mDone = false;
  bool mTooSlow = false; // a picture took longer than mMaxPictureMs: done after this step
  bool mReducing; // this level is tried drawn reduced (while the renderer measured for draws so)
  std::size_t mLevel = 0;
  int mLo = 1, mHi = 1; // the bisection's bracket at this level, in the pixels it is drawn with
  int mWidest = 1;      // no level above one measured at the whole size needs wider
  std::vector<std::pair<int, double>> mErrors; // widths tried at this level, with their errors
  CompensationCurve mCurve;
};

// The whole measurement at once for `frame`'s hair seen from `camera` at the frame's picture size,
// drawn as its renderer draws it: forms every strand (RenderedFrame::formAllStrands) and waits.
// About 40 pictures; `maxPictureMs` as CompensationMeasure's.
CompensationCurve measureCompensation(RenderedFrame& frame, const compute::PreparedScene& prepared,
                                      const compute::Camera& camera, const RenderStyle& style,
                                      std::optional<double> maxPictureMs = std::nullopt);

// The same for `scene`'s hairstyle at rest (key 0 of key frames) drawn as `picture` says: a frame
// at rest of its own, made, formed and measured, for an animation that has yet to draw its first
// frame. `prepared` is lent to the frame while it is made (RenderedFrame).
CompensationCurve measureCompensationAtRest(const engine::Context& context, compute::PreparedScene& prepared,
                                            const compute::Scene& scene, PictureOptions picture,
                                            const compute::Camera& camera, std::uint64_t maxBindingBytes = 0,
                                            std::optional<double> maxPictureMs = std::nullopt);

} // namespace hs::app
