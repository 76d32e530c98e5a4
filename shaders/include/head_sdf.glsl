// Head signed distance on the collision grid (values at cell corners): trilinear distance, its
// gradient and pushing a point out of the head. The GLSL statement of compute/geometry/HeadDistanceField.cpp,
// in the same order of operations (change both together); the lockstep tests compare them.
//
// The INCLUDING shader declares, before including this file, with binding indices of its own set:
//   layout(std140, set = 0, binding = ...) uniform SdfGridBlock { GridGpu sdfGrid; };
//   layout(set = 0, binding = ...) uniform samplerBuffer sdfCells; (vec4 texels)
// (head_collision.comp uses kBindingCollisionSdfGrid / kBindingCollisionSdfCells.) Cell (x, y, z),
// index (z * cellsY + y) * cellsX + x, is texels 2 index (its corners v000, v100, v010, v110) and
// 2 index + 1 (v001, v101, v011, v111): a sample is two fetches (HeadDistanceBuffers). No local
// arrays here (see ../shared/LAVAPIPE.md); a texel fetch at a per-invocation index is a vector
// gather on lavapipe, where a storage-buffer read is a loop over the lanes.
#ifndef HAIRSKETCH_HEAD_SDF_GLSL
#define HAIRSKETCH_HEAD_SDF_GLSL

#include "hair_shared.h"

const int kHeadPushIterations = 16;   // HeadDistanceField::kPushIterations (why: see there)
const int kHeadRescueIterations = 8;  // HeadDistanceField::kRescueIterations
const float kHeadMinSlope = 0.25;     // HeadDistanceField::kMinSlope
const float kHeadMaxStepDepths = 1.5; // HeadDistanceField::kMaxStepDepths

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

  int cell = int(2u * ((i.z * sdfGrid.cellsY + i.y) * sdfGrid.cellsX + i.x));
  vec4 low = texelFetch(sdfCells, cell);      // z = 0: v000, v100, v010, v110
  vec4 high = texelFetch(sdfCells, cell + 1); // z = 1: v001, v101, v011, v111
  float v000 = low.x, v100 = low.y, v010 = low.z, v110 = low.w;
  float v001 = high.x, v101 = high.y, v011 = high.z, v111 = high.w;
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

struct HeadPush {
  vec3 p;
  vec3 previous;     // the last step's direction (the rescue's reference)
  float longestStep; // kHeadMaxStepDepths times the first depth below the margin
};

HeadPush headPushFrom(vec3 p) { return HeadPush(p, vec3(0.0), 0.0); }

// Step `iteration` of pushOutOfHead, given the sample (d, g) at s.p: false once s.p is outside by
// `margin` (s unchanged), else s.p moved one step. Kernels whose loop takes other samples too
// (strand_lengths.glsl) call it with theirs, so each of their iterations takes only one.
bool headPushStep(inout HeadPush s, int iteration, float d, vec3 g, float margin) {
  if (d >= margin) return false;
  if (iteration == 0) s.longestStep = kHeadMaxStepDepths * (margin - d);
  bool rescue = iteration >= kHeadPushIterations;
  float slope = length(g);
  vec3 direction = slope > 0.0 ? g / slope : vec3(0.0, 1.0, 0.0);
  if (rescue && dot(direction, s.previous) < 0.0) direction = s.previous;
  s.previous = direction;
  float step = (margin - d) / max(slope, kHeadMinSlope);
  if (!rescue) step = min(step, s.longestStep);
  s.p += (step + 1e-4 * sdfGrid.cellSize.x) * direction;
  return true;
}

// While the distance at p is below `margin`: a Newton step along the gradient to the margin, plus
// 1e-4 of a cell so that a step that lands exactly ends the loop. The slope is taken as at least
// kHeadMinSlope, so a flat spot cannot throw a point far, and a step is at most kHeadMaxStepDepths
// times the point's first depth below the margin, so the point goes out by the nearest way instead
// of through a thin part of the head; where the gradient vanishes the point moves straight up.
// After kHeadPushIterations such steps a point still inside (swinging across a flat cell inside a
// thin part, where the interpolant's gradient points back across it) takes up to
// kHeadRescueIterations uncapped steps, a gradient that turns back against the previous step
// replaced by that step's direction, so it goes on out. One sample per iteration: a point already
// outside costs one sample and is returned unchanged. `distance` is what the last sample found at
// the point returned: at least `margin` when the push ended outside, kHeadUnknownDistance when
// its steps ran out.
const float kHeadUnknownDistance = -3.0e38; // "not sampled where it ended", below any margin
vec3 pushOutOfHeadAt(vec3 p, float margin, out float distance) {
  HeadPush s = headPushFrom(p);
  distance = kHeadUnknownDistance;
  for (int iteration = 0; iteration < kHeadPushIterations + kHeadRescueIterations; ++iteration) {
    vec3 g;
    float d = headDistanceAndGradient(s.p, g);
    if (!headPushStep(s, iteration, d, g, margin)) {
      distance = d;
      break;
    }
  }
  return s.p;
}

vec3 pushOutOfHead(vec3 p, float margin) {
  float unused;
  return pushOutOfHeadAt(p, margin, unused);
}

// One sample and at most one step (HeadDistanceField::stepOutside): pushOutOfHead's first
// iteration, written without a branch, `tangent` the distance linearized at p. The dynamics push a
// mass this way once a sub-step; the loop above would make every group of 8 lanes pay for the
// samples of its deepest mass.
vec3 stepOutOfHead(vec3 p, float margin, out vec4 tangent) {
  vec3 g;
  float d = headDistanceAndGradient(p, g);
  tangent = vec4(g, d - dot(g, p));
  float slope = length(g);
  vec3 direction = mix(vec3(0.0, 1.0, 0.0), g / slope, bvec3(slope > 0.0));
  float step = min((margin - d) / max(slope, kHeadMinSlope), kHeadMaxStepDepths * (margin - d));
  return mix(p, p + (step + 1e-4 * sdfGrid.cellSize.x) * direction, bvec3(d < margin));
}

#endif
