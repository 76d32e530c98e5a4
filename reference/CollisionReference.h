// Plain C++ of head_collision.comp: the same loop over strands and points, with the sampling of
// head_sdf.glsl restated here on the field's grid data rather than taken from HeadDistanceField's
// own sample()/pushOutside() (the code the GLSL was transcribed from): the trilinear value and its
// gradient are written here as sums over the cell's corners weighted by the interpolation weights
// and their derivatives, so a lockstep test checks the kernel's nested interpolation independently
// and only rounding differs.
#pragma once

#include <span>

#include <glm/glm.hpp>

#include "hair_shared.h"

namespace hs::compute {
class HeadDistanceField;
}

namespace hs::compute::reference {

// head_sdf.glsl's pushOutOfHead(): while the sampled distance at p is below `margin` (at most 16
// times), a Newton step to the margin along the interpolant's gradient. For the dynamics reference's
// collision callback, so that it too can leave HeadDistanceField::pushOutside() out.
glm::vec3 headPushOutside(const HeadDistanceField& field, glm::vec3 p, float margin);
// head_sdf.glsl's headDistance(): the sampled distance at p.
float headDistance(const HeadDistanceField& field, glm::vec3 p);
// head_sdf.glsl's headDistanceAndGradient(): the sampled distance at p and its gradient.
float headDistance(const HeadDistanceField& field, glm::vec3 p, glm::vec3& gradient);

// Pushes renderPoints[firstRenderPoint + 1 .. + renderPointCount) of every strand out of the head
// to at least `margin` (xyz only, w kept; roots and points already outside untouched), in place.
void headCollision(std::span<const gpu::StrandGpu> strands, std::span<glm::vec4> renderPoints,
                   const HeadDistanceField& field, float margin);

} // namespace hs::compute::reference
