// Plain C++ of head_collision.comp: the same loop over strands and points, with the sampling done by
// HeadDistanceField's own methods (the C++ statement of head_sdf.glsl, in the same order of
// operations), so a lockstep test compares the kernel with it and only rounding differs.
#pragma once

#include <span>

#include <glm/glm.hpp>

#include "hair_shared.h"

namespace hs::compute {
class HeadDistanceField;
}

namespace hs::compute::reference {

// Pushes renderPoints[firstRenderPoint + 1 .. + renderPointCount) of every strand out of the head
// to at least `margin` (xyz only, w kept; roots and points already outside untouched), in place.
void headCollision(std::span<const gpu::StrandGpu> strands, std::span<glm::vec4> renderPoints,
                   const HeadDistanceField& field, float margin);

} // namespace hs::compute::reference
