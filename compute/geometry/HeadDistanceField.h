// The head's signed distance sampled once on a regular grid of cubic cells (values at cell corners),
// in the layout the GPU reads (GridGpu + float[]). Collision and dynamics kernels sample this grid
// instead of the head's own SDF, so any head (procedural or OBJ) costs the GPU eight loads a query.
// distance()/gradient()/pushOutside() are the C++ statement of shaders/include/head_sdf.glsl, in the
// same order of operations, and are what the lockstep tests compare the kernels with.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "hair_shared.h"

namespace hs::compute {

class Head;

class HeadDistanceField {
public:
  static constexpr int kMinResolution = 8;
  static constexpr int kMaxResolution = 256;
  // Padding of the head mesh's bounds on every side, as a fraction of its largest extent: room for
  // the hair's first centimetres, where collisions happen, to be inside the grid.
  static constexpr float kPadding = 0.15f;
  // Steps of pushOutside(). The sampled fields under-estimate distance (|gradient| < 1 where the
  // built-in head's smooth unions blend), so each step closes only part of the gap: measured on 8,760
  // random points inside the built-in head (margin 0.02 skull radii, resolution 64), 4 steps left
  // 24% short of 0.99 margin (2.6% still inside), 8 left 4.6%, 16 left 0.02%, 24 none. Points outside
  // stop after one sample, so the extra steps cost only where a point is inside.
  static constexpr int kPushIterations = 24;

  // `resolution`: cells along the longest side of the padded box, in [8, 256]; otherwise throws
  // std::invalid_argument naming the value.
  HeadDistanceField(const Head& head, int resolution);

  const gpu::GridGpu& grid() const { return mGrid; }
  // One value per cell corner, index = (z * (cellsY + 1) + y) * (cellsX + 1) + x.
  const std::vector<float>& values() const { return mValues; }

  // Trilinear sample; outside the grid, the sample at p clamped into the grid plus the distance from
  // p to the grid box (so it keeps growing away from the head).
  float distance(glm::vec3 p) const;
  // Unit direction of increasing distance (central differences, step half a cell); (0,1,0) where
  // the field is flat.
  glm::vec3 gradient(glm::vec3 p) const;
  // While distance < margin (at most kPushIterations times): p += (margin - distance) * gradient.
  glm::vec3 pushOutside(glm::vec3 p, float margin) const;

private:
  float corner(std::uint32_t x, std::uint32_t y, std::uint32_t z) const;

  gpu::GridGpu mGrid{};
  std::vector<float> mValues;
};

} // namespace hs::compute
