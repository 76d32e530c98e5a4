// How the scalp patch is fitted over a head: settings a scene file stores (geometry/ScalpPatch.h
// does the fit).
#pragma once

namespace hs::compute {

struct ScalpFitOptions {
  // Angular extent of the patch as seen from the skull centre, degrees: from ear to ear across the
  // crown (u), and from the forehead hairline to the nape (v).
  float lateralDegrees = 200.0f;
  float sagittalDegrees = 210.0f;
  // Tilt of the patch toward the back of the head, degrees (the hairline sits higher in front).
  float backTiltDegrees = 15.0f;
  // Control points are lifted this far above the head surface (scene units) so the patch
  // between them stays outside the head.
  float lift = 0.002f;
};

} // namespace hs::compute
