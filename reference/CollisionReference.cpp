// CPU twin of head_collision.comp and head_sdf.glsl; see CollisionReference.h.
#include "CollisionReference.h"

#include <cstddef>
#include <vector>

#include "HeadDistanceField.h" // only its grid (GridGpu and the corner values), the kernel's input

namespace hs::compute::reference {
namespace {

// head_sdf.glsl's kHeadPushIterations.
constexpr int kPushIterations = 24;

// The sampled field as the kernel sees it: the grid block and the corner values.
class GridSampler {
public:
  GridSampler(const gpu::GridGpu& grid, const std::vector<float>& values) : mGrid(grid), mValues(values) {}

  float corner(std::uint32_t x, std::uint32_t y, std::uint32_t z) const {
    return mValues[(std::size_t{z} * (mGrid.cellsY + 1u) + y) * (mGrid.cellsX + 1u) + x];
  }

  // Trilinear inside the grid; outside, the sample at the clamped point plus the distance to the box.
  float distance(glm::vec3 p) const {
    const glm::vec3 origin(mGrid.origin);
    const glm::vec3 cellSize(mGrid.cellSize);
    const glm::vec3 cells(glm::uvec3(mGrid.cellsX, mGrid.cellsY, mGrid.cellsZ));
    const glm::vec3 boxMax = origin + cells * cellSize;
    const glm::vec3 q = glm::clamp(p, origin, boxMax);
    const float outside = glm::length(p - q);
    const glm::vec3 local = (q - origin) / cellSize;
    // The last corner row belongs to the last cell, so a point on the far face stays in range.
    const glm::vec3 base = glm::min(glm::floor(local), cells - glm::vec3(1.0f));
    const glm::vec3 f = local - base;
    const glm::uvec3 i(base);

    const float v000 = corner(i.x, i.y, i.z);
    const float v100 = corner(i.x + 1u, i.y, i.z);
    const float v010 = corner(i.x, i.y + 1u, i.z);
    const float v110 = corner(i.x + 1u, i.y + 1u, i.z);
    const float v001 = corner(i.x, i.y, i.z + 1u);
    const float v101 = corner(i.x + 1u, i.y, i.z + 1u);
    const float v011 = corner(i.x, i.y + 1u, i.z + 1u);
    const float v111 = corner(i.x + 1u, i.y + 1u, i.z + 1u);
    const float v00 = v000 + (v100 - v000) * f.x;
    const float v10 = v010 + (v110 - v010) * f.x;
    const float v01 = v001 + (v101 - v001) * f.x;
    const float v11 = v011 + (v111 - v011) * f.x;
    const float v0 = v00 + (v10 - v00) * f.y;
    const float v1 = v01 + (v11 - v01) * f.y;
    const float v = v0 + (v1 - v0) * f.z;
    return v + outside;
  }

  // Central differences half a cell apart; straight up where the field is flat.
  glm::vec3 gradient(glm::vec3 p) const {
    const float h = 0.5f * mGrid.cellSize.x;
    const glm::vec3 g(distance(p + glm::vec3(h, 0.0f, 0.0f)) - distance(p - glm::vec3(h, 0.0f, 0.0f)),
                      distance(p + glm::vec3(0.0f, h, 0.0f)) - distance(p - glm::vec3(0.0f, h, 0.0f)),
                      distance(p + glm::vec3(0.0f, 0.0f, h)) - distance(p - glm::vec3(0.0f, 0.0f, h)));
    const float len = glm::length(g);
    if (!(len > 0.0f)) return glm::vec3(0.0f, 1.0f, 0.0f);
    return g / len;
  }

  // The sampled field under-estimates distance where the head's shapes blend, so one step may
  // fall short: repeat until the point is out or the iterations run out.
  glm::vec3 pushOutside(glm::vec3 p, float margin) const {
    for (int iteration = 0; iteration < kPushIterations; ++iteration) {
      const float d = distance(p);
      if (d >= margin) break;
      p += (margin - d) * gradient(p);
    }
    return p;
  }

private:
  const gpu::GridGpu& mGrid;
  const std::vector<float>& mValues;
};

} // namespace

glm::vec3 headPushOutside(const HeadDistanceField& field, glm::vec3 p, float margin) {
  return GridSampler(field.grid(), field.values()).pushOutside(p, margin);
}

void headCollision(std::span<const gpu::StrandGpu> strands, std::span<glm::vec4> renderPoints,
                   const HeadDistanceField& field, float margin) {
  const GridSampler sampler(field.grid(), field.values());
  for (const gpu::StrandGpu& strand : strands) {
    // k = 0 is the root: it stays on the scalp.
    for (std::uint32_t k = 1; k < strand.renderPointCount; ++k) {
      glm::vec4& point = renderPoints[std::size_t{strand.firstRenderPoint} + k];
      const glm::vec3 p(point);
      const glm::vec3 moved = sampler.pushOutside(p, margin);
      if (moved != p) point = glm::vec4(moved, point.w);
    }
  }
}

} // namespace hs::compute::reference
