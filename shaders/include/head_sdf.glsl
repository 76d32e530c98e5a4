// Head signed distance on the collision grid (values at cell corners): trilinear distance, its
// gradient and pushing a point out of the head. The GLSL statement of compute/geometry/HeadDistanceField.cpp,
// in the same order of operations (change both together); the lockstep tests compare them.
//
// The INCLUDING shader declares, before including this file, with binding indices of its own set:
//   layout(std140, set = 0, binding = ...) uniform SdfGridBlock { GridGpu sdfGrid; };
//   layout(std430, set = 0, binding = ...) readonly buffer SdfValueBuffer { float sdfValues[]; };
// (head_collision.comp uses kBindingCollisionSdfGrid / kBindingCollisionSdfValues.) Corner
// (x, y, z) is sdfValues[(z * (cellsY + 1) + y) * (cellsX + 1) + x]. No local arrays here: corners
// are read straight from the buffer (see ../shared/LAVAPIPE.md).
#ifndef HAIRSKETCH_HEAD_SDF_GLSL
#define HAIRSKETCH_HEAD_SDF_GLSL

#include "hair_shared.h"

const int kHeadPushIterations = 24; // HeadDistanceField::kPushIterations (why 24: see there)

float headSdfCorner(uint x, uint y, uint z) {
  return sdfValues[(z * (sdfGrid.cellsY + 1u) + y) * (sdfGrid.cellsX + 1u) + x];
}

// Trilinear sample; outside the grid, the sample at p clamped into the grid plus the distance from
// p to the grid box.
float headDistance(vec3 p) {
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
  return v + outside;
}

// Unit direction of increasing distance: central differences with a step of half a cell; (0,1,0)
// where the field is flat.
vec3 headGradient(vec3 p) {
  float h = 0.5 * sdfGrid.cellSize.x;
  vec3 g = vec3(headDistance(p + vec3(h, 0.0, 0.0)) - headDistance(p - vec3(h, 0.0, 0.0)),
                headDistance(p + vec3(0.0, h, 0.0)) - headDistance(p - vec3(0.0, h, 0.0)),
                headDistance(p + vec3(0.0, 0.0, h)) - headDistance(p - vec3(0.0, 0.0, h)));
  float len = length(g);
  if (!(len > 0.0)) return vec3(0.0, 1.0, 0.0);
  return g / len;
}

// While headDistance(p) < margin, at most kHeadPushIterations times: p += (margin - d) * gradient.
vec3 pushOutOfHead(vec3 p, float margin) {
  for (int iteration = 0; iteration < kHeadPushIterations; ++iteration) {
    float d = headDistance(p);
    if (d >= margin) break;
    p += (margin - d) * headGradient(p);
  }
  return p;
}

#endif
