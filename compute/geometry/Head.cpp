// The parts of Head shared by every kind of head: the numerical gradient of the signed distance,
// pushing a point out of the head along it, and ray casts into its mesh.
#include "Head.h"

#include <algorithm>
#include <cmath>

namespace hs::compute {

glm::vec3 Head::gradient(glm::vec3 p) const {
  // A step of 1e-4 skull radii is well below any feature of a head yet far above float noise at
  // head scale, so central differences are accurate to a few 1e-3 of a radian.
  const float h = std::max(1e-4f * mSkull.radius, 1e-7f);
  const glm::vec3 g(signedDistance(p + glm::vec3(h, 0, 0)) - signedDistance(p - glm::vec3(h, 0, 0)),
                    signedDistance(p + glm::vec3(0, h, 0)) - signedDistance(p - glm::vec3(0, h, 0)),
                    signedDistance(p + glm::vec3(0, 0, h)) - signedDistance(p - glm::vec3(0, 0, h)));
  const float len = glm::length(g);
  if (!(len > 0.0f) || !std::isfinite(len)) {
    // Flat or undefined field (deep inside a sampled grid cell, or at a medial point): fall back
    // to pointing away from the skull centre, which is "out" for any head.
    const glm::vec3 away = p - mSkull.center;
    const float awayLength = glm::length(away);
    return awayLength > 0.0f ? away / awayLength : mSkull.up;
  }
  return g / len;
}

std::optional<RayHit> Head::raycast(glm::vec3 origin, glm::vec3 direction) const {
  std::call_once(mBvhBuilt, [this] { mBvh = std::make_unique<MeshBvh>(mMesh); });
  return mBvh->raycast(origin, direction);
}

glm::vec3 Head::pushOutside(glm::vec3 p, float margin) const {
  constexpr int kMaxIterations = 32;
  for (int i = 0; i < kMaxIterations; ++i) {
    const float d = signedDistance(p);
    if (d >= margin) {
      return p;
    }
    // Step a little past the target so that curvature does not leave us just short every time.
    p += (margin - d + 1e-6f * mSkull.radius) * gradient(p);
  }
  return p;
}

} // namespace hs::compute
