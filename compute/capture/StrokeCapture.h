// Capture (§3.1-§3.4): a raw pen stroke on the screen becomes a skeleton strand's 3D control points
// with per-point style. Input-time work on the host; the live app and scene loading both use it, so
// a replayed scene reproduces exactly.
#pragma once

#include <stdexcept>
#include <vector>

#include <glm/glm.hpp>

#include "LoopGesture.h"
#include "Stroke.h"
#include "StyleMapping.h"

namespace hs::compute {

class Head;
class ScalpPatch;






// Thrown for a stroke that cannot become a wisp ("stroke starts off the scalp at pixel (412, 80)").
class CaptureError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

class StrokeCapture {
public:
  // Throws std::invalid_argument for options that cannot work (spacing <= 0, fewer than 2 points,
  // a negative margin).
  StrokeCapture(const Head& head, const ScalpPatch& patch, StyleMapping style = {},
                CaptureOptions options = {});

  // Root: the first sample's ray must hit the patch. Later samples: lifted onto the invisible plane
  // through the root facing the camera, kept out of the head (depth test against the head, then
  // pushed outside by the margin); loops become helices; style from pressure and tilt.
  CapturedWisp capture(const Stroke& stroke) const;

  // Style of already-captured points from a sample (same curves as capture()).
  float closenessFor(const StrokeSample& s) const;
  float fuzzinessFor(const StrokeSample& s) const;
  // The pen's angle from vertical in degrees, combining both tilt components:
  // atan(sqrt(tan^2 tiltX + tan^2 tiltY)), the angle between the pen and the tablet normal.
  static float tiltMagnitudeDegrees(const StrokeSample& s);

private:
  const Head& mHead;
  const ScalpPatch& mPatch;
  StyleMapping mStyle;
  CaptureOptions mOptions;
};

} // namespace hs::compute
