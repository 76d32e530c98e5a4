// Head signed distance on the collision grid (values at cell corners): trilinear distance, its
// gradient and pushing a point out of the head. The GLSL statement of compute/geometry/HeadDistanceField.cpp,
// in the same order of operations (change both together); the lockstep tests compare them.
//
// The INCLUDING shader declares, before including this file, with binding indices of its own set:
//   layout(std140, set = 0, binding = ...) uniform SdfGridBlock { GridGpu sdfGrid; };
//   layout(set = 0, binding = ...) uniform samplerBuffer sdfValues; (a texel buffer of floats)
// (head_collision.comp uses kBindingCollisionSdfGrid / kBindingCollisionSdfValues.) Corner
// (x, y, z) is texel (z * (cellsY + 1) + y) * (cellsX + 1) + x. No local arrays here: corners
// are fetched straight from the buffer (see ../shared/LAVAPIPE.md); a texel fetch at a
// per-invocation index is one vector gather on lavapipe, a storage-buffer read a loop over lanes.
#ifndef HAIRSKETCH_HEAD_SDF_GLSL
#define HAIRSKETCH_HEAD_SDF_GLSL

#include "hair_shared.h"

const int kHeadPushIterations = 16;   // HeadDistanceField::kPushIterations (why 16: see there)
const float kHeadMinSlope = 0.25;     // HeadDistanceField::kMinSlope

float headSdfCorner(uint x, uint y, uint z) {
  return texelFetch(sdfValues, int((z * (sdfGrid.cellsY + 1u) + y) * (sdfGrid.cellsX + 1u) + x)).r;
}

// Trilinear sample and its gradient, both from the same 8 corners; outside the grid, the sample at
// p clamped into the grid plus the distance from p to the grid box (whose gradient points away from
// the box).
float headDistanceAndGradient(vec3 p, out vec3 gradient) {
  vec3 origin = sdfGrid.origin.xyz;
  vec3 cellSize = sdfGrid.cellSize.xyz;
  vec3 cells = vec3(uvec3(sdfGrid.cellsX, sdfGrid.cellsY, sdfGrid.cellsZ));
  vec3 boxMax = origin + cells * cellSize;
  vec3 q = clamp(p, origin, boxMax);
  float outside = length(p - q);
  vec3 local = (q - origin) / cellSize;
  vec3 base = min(floor(local), cells - vec3(1.0));
  vec3 f = local - base;
  uvec3 i = uvec3(base);

  float v000 = headSdfCorner(i.x, i.y, i.z);
  float v100 = headSdfCorner(i.x + 1u, i.y, i.z);
  float v010 = headSdfCorner(i.x, i.y + 1u, i.z);
  float v110 = headSdfCorner(i.x + 1u, i.y + 1u, i.z);
  float v001 = headSdfCorner(i.x, i.y, i.z + 1u);
  float v101 = headSdfCorner(i.x + 1u, i.y, i.z + 1u);
  float v011 = headSdfCorner(i.x, i.y + 1u, i.z + 1u);
  float v111 = headSdfCorner(i.x + 1u, i.y + 1u, i.z + 1u);
  float v00 = v000 + (v100 - v000) * f.x;
  float v10 = v010 + (v110 - v010) * f.x;
  float v01 = v001 + (v101 - v001) * f.x;
  float v11 = v011 + (v111 - v011) * f.x;
  float v0 = v00 + (v10 - v00) * f.y;
  float v1 = v01 + (v11 - v01) * f.y;
  float v = v0 + (v1 - v0) * f.z;

  // d/dx: the x differences of the four cell edges, interpolated in y then z; likewise y and z.
  float dx0 = (v100 - v000) + ((v110 - v010) - (v100 - v000)) * f.y;
  float dx1 = (v101 - v001) + ((v111 - v011) - (v101 - v001)) * f.y;
  float dx = dx0 + (dx1 - dx0) * f.z;
  float dy = (v10 - v00) + ((v11 - v01) - (v10 - v00)) * f.z;
  float dz = v1 - v0;
  gradient = vec3(dx, dy, dz) / cellSize;
  if (outside > 0.0) gradient += (p - q) / outside;
  return v + outside;
}

float headDistance(vec3 p) {
  vec3 unused;
  return headDistanceAndGradient(p, unused);
}

// While the distance at p is below `margin`, at most kHeadPushIterations times: a Newton step along
// the gradient to the margin, plus 1e-4 of a cell so that a step that lands exactly ends the loop.
// The slope is taken as at least kHeadMinSlope, so a flat spot cannot throw a point far; where the
// gradient vanishes the point moves straight up. A gradient that turns back against the previous
// step (a flat cell inside a thin part of the head, where the interpolant's gradient points back
// across it) is replaced by that step's direction, so the point goes on out instead of swinging
// between the two sides. One sample per iteration: a point already outside costs one sample and
// is returned unchanged.
vec3 pushOutOfHead(vec3 p, float margin) {
  float overshoot = 1e-4 * sdfGrid.cellSize.x;
  vec3 previous = vec3(0.0);
  for (int iteration = 0; iteration < kHeadPushIterations; ++iteration) {
    vec3 g;
    float d = headDistanceAndGradient(p, g);
    if (d >= margin) break;
    float slope = length(g);
    vec3 direction = slope > 0.0 ? g / slope : vec3(0.0, 1.0, 0.0);
    if (dot(direction, previous) < 0.0) direction = previous;
    previous = direction;
    p += ((margin - d) / max(slope, kHeadMinSlope) + overshoot) * direction;
  }
  return p;
}

#endif
