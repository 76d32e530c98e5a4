// The head's signed distance sampled once on a regular grid of cubic cells (values at cell corners),
// in the layout the GPU reads (GridGpu + float[]). Collision and dynamics kernels sample this grid
// instead of the head's own SDF, so any head (procedural or OBJ) costs the GPU eight loads a query.
// distance()/sample()/pushOutside() are the C++ statement of shaders/include/head_sdf.glsl, in the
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
  // Steps of pushOutside(): up to kPushIterations Newton steps to the margin along the trilinear
  // gradient, the slope taken as at least kMinSlope, each at most kMaxStepDepths times the point's
  // first depth below the margin, so a point goes out by the nearest way instead of being thrown
  // through a thin part of the head (the nose, an ear) and on through the face. A point still
  // inside after them (it swings across a flat cell inside a thin part) takes up to
  // kRescueIterations uncapped steps, each gradient that turns back against the previous step
  // replaced by that step's direction, which carries it on out. Measured on the built-in head at
  // resolution 64 (mesh vertices pushed in along their normals, margin 3 mm; PushOutsideGoesOutByTheNearestWay):
  // without the cap, 4.8 % of the points 1 cm deep travelled more than 3 times their depth, up to
  // 49 times (out through the back of the head); with it 0.4 %, and every point ends outside.
  // Points outside stop after one sample, so the extra steps cost only where a point is inside.
  static constexpr int kPushIterations = 16;
  static constexpr int kRescueIterations = 8;
  static constexpr float kMinSlope = 0.25f;
  static constexpr float kMaxStepDepths = 1.5f;

  // `resolution`: cells along the longest side of the padded box, in [8, 256]; otherwise throws
  // std::invalid_argument naming the value.
  HeadDistanceField(const Head& head, int resolution);

  // grid().cellSize.w is slopeBound().
  const gpu::GridGpu& grid() const { return mGrid; }
  // A bound on the sampled distance's slope: |distance(p) - distance(q)| <= slopeBound() |p - q|
  // for any p and q, inside the grid or not. So a point within (distance(q) - margin) /
  // slopeBound() of a point q already sampled is outside the margin without a sample of its own.
  float slopeBound() const { return mGrid.cellSize.w; }
  // One value per cell corner, index = (z * (cellsY + 1) + y) * (cellsX + 1) + x.
  const std::vector<float>& values() const { return mValues; }

  // Trilinear sample; outside the grid, the sample at p clamped into the grid plus the distance from
  // p to the grid box (so it keeps growing away from the head).
  float distance(glm::vec3 p) const;
  struct Sample {
    float distance;
    glm::vec3 gradient; // of the trilinear interpolant in the point's cell (not normalised)
  };
  // distance() and its gradient from the same eight corners.
  Sample sample(glm::vec3 p) const;
  // Unit direction of increasing distance; (0,1,0) where the field is flat.
  glm::vec3 gradient(glm::vec3 p) const;
  // While distance < margin: a Newton step to the margin along the gradient (slope at least
  // kMinSlope, at most kMaxStepDepths times the first depth below the margin) plus 1e-4 of a cell,
  // kPushIterations times at most, then up to kRescueIterations uncapped steps that never turn
  // back against the last.
  glm::vec3 pushOutside(glm::vec3 p, float margin) const;
  // One sample and at most one step: pushOutside()'s first iteration, the point moved one capped
  // Newton step toward the margin if it is inside, and `tangent` the distance linearized at p,
  // distance(x) ~ dot(tangent.xyz, x) + tangent.w near it. The
  // dynamics push each mass this way once a sub-step (dynamics.comp): the later sweeps collide with
  // the tangent and the next sub-step samples again, so a mass still inside after one step goes on
  // out over the following ones, without a loop whose every group pays for its deepest mass.
  glm::vec3 stepOutside(glm::vec3 p, float margin, glm::vec4& tangent) const;

private:
  float corner(std::uint32_t x, std::uint32_t y, std::uint32_t z) const;

  gpu::GridGpu mGrid{};
  std::vector<float> mValues;
};

} // namespace hs::compute
