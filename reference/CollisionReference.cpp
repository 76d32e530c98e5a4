#include "CollisionReference.h"

#include "HeadDistanceField.h"

namespace hs::compute::reference {

void headCollision(std::span<const gpu::StrandGpu> strands, std::span<glm::vec4> renderPoints,
                   const HeadDistanceField& field, float margin) {
  for (const gpu::StrandGpu& strand : strands) {
    // k = 0 is the root: it stays on the scalp.
    for (std::uint32_t k = 1; k < strand.renderPointCount; ++k) {
      glm::vec4& point = renderPoints[std::size_t{strand.firstRenderPoint} + k];
      const glm::vec3 p(point);
      const glm::vec3 moved = field.pushOutside(p, margin);
      if (moved != p) point = glm::vec4(moved, point.w);
    }
  }
}

} // namespace hs::compute::reference
