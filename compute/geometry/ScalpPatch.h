// The 6x6 Catmull-Rom patch fitted over the skull (§3.1, §4.2.1 of the paper). Roots of wisps live
// in its (u,v) space; the GPU evaluates the same surface from the same 36 control points.
//
// Surface definition (the GLSL in shaders/include/scalp_patch.glsl evaluates exactly this):
// uniform Catmull-Rom (tension 1/2) through all 6 control points in each direction; u and v in
// [0,1] are clamped, s = u * 5, segment i = min(floor(s), 4), t = s - i; the missing end neighbours
// are P[-1] = 2 P[0] - P[1] and P[6] = 2 P[5] - P[4]. Control point (iu, iv) is
// controlPoints[iv * 6 + iu]. The normal is normalize(dP/du x dP/dv), which the fit makes point
// out of the head.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "ScalpFit.h"
#include "hair_shared.h"

namespace hs::compute {

class Head;

struct PatchHit {
  glm::vec2 uv{0.0f};
  glm::vec3 position{0.0f};
  float t = 0.0f; // distance along the unit ray direction
};


class ScalpPatch {
public:
  static constexpr int kGrid = static_cast<int>(gpu::kPatchGridSize);

  explicit ScalpPatch(const std::array<glm::vec3, 36>& controlPoints);
  // Fits the patch over the top of `head` using head.skull(): u runs from the left ear over the
  // crown to the right ear, v from the forehead to the nape.
  static ScalpPatch fit(const Head& head, const ScalpFitOptions& options = {});

  glm::vec3 position(glm::vec2 uv) const;
  glm::vec3 normal(glm::vec2 uv) const;
  glm::vec3 derivativeU(glm::vec2 uv) const;
  glm::vec3 derivativeV(glm::vec2 uv) const;

  // The (u,v) whose surface point is closest to p (Newton on the squared distance from the best
  // point of a coarse grid). For a point on the patch this inverts position() to ~1e-5.
  glm::vec2 closestUV(glm::vec3 p) const;
  // Nearest intersection of a ray with the patch, if any.
  std::optional<PatchHit> raycast(glm::vec3 origin, glm::vec3 direction) const;

  const std::array<glm::vec3, 36>& controlPoints() const { return mControlPoints; }
  gpu::ScalpPatchGpu toGpu() const;

private:
  std::array<glm::vec3, 36> mControlPoints;
  // The surface sampled on a (48+1)^2 grid once, for ray casts and the closest-uv start point.
  std::vector<glm::vec3> mTessellation;
};

} // namespace hs::compute
