// CPU twin of head_collision.comp and head_sdf.glsl; see CollisionReference.h.
#include "CollisionReference.h"

#include <algorithm>
#include <cstddef>
#include <vector>

#include "HeadDistanceField.h" // only its grid (GridGpu and the corner values), the kernel's input

namespace hs::compute::reference {
namespace {

// head_sdf.glsl's kHeadPushIterations, kHeadRescueIterations, kHeadMinSlope and kHeadMaxStepDepths.
constexpr int kPushIterations = 16;
constexpr int kRescueIterations = 8;
constexpr float kMinSlope = 0.25f;
constexpr float kMaxStepDepths = 1.5f;

// The sampled field as the kernel sees it: the grid block and the corner values.
class GridSampler {
public:
  GridSampler(const gpu::GridGpu& grid, const std::vector<float>& values) : mGrid(grid), mValues(values) {}

  float corner(std::uint32_t x, std::uint32_t y, std::uint32_t z) const {
    return mValues[(std::size_t{z} * (mGrid.cellsY + 1u) + y) * (mGrid.cellsX + 1u) + x];
  }

  // Trilinear inside the grid, with the gradient of that interpolant; outside, the sample at the
  // clamped point plus the distance to the box (and that distance's gradient).
  float distance(glm::vec3 p, glm::vec3& gradient) const {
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

    // c[z][y][x]: the cell's corners; the value is the sum of each corner times its weight, and
    // each partial derivative the sum of each corner times the derivative of its weight.
    float c[2][2][2];
    for (std::uint32_t z = 0; z < 2; ++z)
      for (std::uint32_t y = 0; y < 2; ++y)
        for (std::uint32_t x = 0; x < 2; ++x) c[z][y][x] = corner(i.x + x, i.y + y, i.z + z);
    float value = 0.0f;
    glm::vec3 slope(0.0f);
    for (int z = 0; z < 2; ++z)
      for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 2; ++x) {
          const float wx = x ? f.x : 1.0f - f.x;
          const float wy = y ? f.y : 1.0f - f.y;
          const float wz = z ? f.z : 1.0f - f.z;
          const float sx = x ? 1.0f : -1.0f;
          const float sy = y ? 1.0f : -1.0f;
          const float sz = z ? 1.0f : -1.0f;
          value += c[z][y][x] * wx * wy * wz;
          slope += c[z][y][x] * glm::vec3(sx * wy * wz, wx * sy * wz, wx * wy * sz);
        }
    gradient = slope / cellSize;
    if (outside > 0.0f) gradient += (p - q) / outside;
    return value + outside;
  }

  // Newton steps to the margin along the interpolant's gradient, the slope taken as at least 1/4,
  // each overshooting by 1e-4 of a cell and, for the first 16, no longer than 1.5 times the first
  // depth below the margin; straight up where the gradient vanishes. Then up to 8 steps more
  // without that bound, on along the last step where the gradient turns back against it.
  glm::vec3 pushOutside(glm::vec3 p, float margin) const {
    glm::vec3 last(0.0f);
    float longest = 0.0f;
    for (int iteration = 0; iteration < kPushIterations + kRescueIterations; ++iteration) {
      glm::vec3 g;
      const float d = distance(p, g);
      if (d >= margin) break;
      if (iteration == 0) longest = kMaxStepDepths * (margin - d);
      const bool rescue = iteration >= kPushIterations;
      const float slope = glm::length(g);
      glm::vec3 up = slope > 0.0f ? g / slope : glm::vec3(0.0f, 1.0f, 0.0f);
      if (rescue && glm::dot(up, last) < 0.0f) up = last;
      last = up;
      const float step = (margin - d) / std::max(slope, kMinSlope);
      p += ((rescue ? step : std::min(step, longest)) + 1e-4f * mGrid.cellSize.x) * up;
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

float headDistance(const HeadDistanceField& field, glm::vec3 p) {
  glm::vec3 gradient;
  return GridSampler(field.grid(), field.values()).distance(p, gradient);
}

float headDistance(const HeadDistanceField& field, glm::vec3 p, glm::vec3& gradient) {
  return GridSampler(field.grid(), field.values()).distance(p, gradient);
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
