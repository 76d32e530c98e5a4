// Sampling the head's signed distance onto the collision grid, and the grid's trilinear queries.
// The arithmetic below is mirrored line by line in shaders/include/head_sdf.glsl: change both.
#include "HeadDistanceField.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "Head.h"

namespace hs::compute {

HeadDistanceField::HeadDistanceField(const Head& head, int resolution) {
  if (resolution < kMinResolution || resolution > kMaxResolution) {
    throw std::invalid_argument("head distance field: resolution " + std::to_string(resolution) +
                                " is outside [" + std::to_string(kMinResolution) + ", " +
                                std::to_string(kMaxResolution) + "] (cells along the longest side)");
  }
  const Bounds bounds = head.mesh().bounds();
  const glm::vec3 extent = bounds.extent();
  const float largest = std::max({extent.x, extent.y, extent.z});
  if (!(largest > 0.0f) || !std::isfinite(largest)) {
    throw std::invalid_argument("head distance field: head mesh of " + head.description() +
                                " has empty or non-finite bounds");
  }
  const float pad = kPadding * largest;
  const float cell = (largest + 2.0f * pad) / static_cast<float>(resolution);
  glm::uvec3 cells{0u};
  for (int a = 0; a < 3; ++a) {
    // The small tolerance keeps the longest side at exactly `resolution` cells despite rounding.
    const float wanted = std::ceil((extent[a] + 2.0f * pad) / cell - 1e-4f);
    cells[a] = static_cast<std::uint32_t>(std::clamp(wanted, 1.0f, static_cast<float>(resolution)));
  }
  const glm::vec3 origin = bounds.center() - 0.5f * glm::vec3(cells) * cell;
  mGrid.origin = glm::vec4(origin, 1.0f);
  mGrid.cellSize = glm::vec4(cell, cell, cell, 0.0f);
  mGrid.cellsX = cells.x;
  mGrid.cellsY = cells.y;
  mGrid.cellsZ = cells.z;
  mGrid.pad0 = 0u;

  const std::uint32_t nx = cells.x + 1u;
  const std::uint32_t ny = cells.y + 1u;
  const std::uint32_t nz = cells.z + 1u;
  mValues.resize(std::size_t{nx} * ny * nz);
  std::size_t index = 0;
  for (std::uint32_t z = 0; z < nz; ++z)
    for (std::uint32_t y = 0; y < ny; ++y)
      for (std::uint32_t x = 0; x < nx; ++x)
        mValues[index++] = head.signedDistance(origin + glm::vec3(glm::uvec3(x, y, z)) * cell);

  // The interpolant's gradient is multilinear in a cell, so its length is largest at a corner,
  // where it is the corner's three edge differences over the cell size. Outside the box the
  // distance to the box adds a slope of 1 at right angles to the clamped part: sqrt(L^2 + 1) bounds
  // the slope everywhere.
  float largestSlope = 0.0f;
  for (std::uint32_t z = 0; z < cells.z; ++z)
    for (std::uint32_t y = 0; y < cells.y; ++y)
      for (std::uint32_t x = 0; x < cells.x; ++x)
        for (std::uint32_t c = 0; c < 8u; ++c) {
          const std::uint32_t cx = x + (c & 1u), cy = y + ((c >> 1) & 1u), cz = z + ((c >> 2) & 1u);
          const float here = corner(cx, cy, cz);
          const glm::vec3 edges(corner(2u * x + 1u - cx, cy, cz) - here, corner(cx, 2u * y + 1u - cy, cz) - here,
                                corner(cx, cy, 2u * z + 1u - cz) - here);
          largestSlope = std::max(largestSlope, glm::length(edges) / cell);
        }
  mGrid.cellSize.w = std::sqrt(largestSlope * largestSlope + 1.0f);
}

float HeadDistanceField::corner(std::uint32_t x, std::uint32_t y, std::uint32_t z) const {
  return mValues[(std::size_t{z} * (mGrid.cellsY + 1u) + y) * (mGrid.cellsX + 1u) + x];
}

float HeadDistanceField::distance(glm::vec3 p) const { return sample(p).distance; }

HeadDistanceField::Sample HeadDistanceField::sample(glm::vec3 p) const {
  const glm::vec3 origin(mGrid.origin);
  const glm::vec3 cellSize(mGrid.cellSize);
  const glm::vec3 cells(glm::uvec3(mGrid.cellsX, mGrid.cellsY, mGrid.cellsZ));
  const glm::vec3 boxMax = origin + cells * cellSize;
  const glm::vec3 q = glm::clamp(p, origin, boxMax);
  const float outside = glm::length(p - q);
  const glm::vec3 local = (q - origin) / cellSize;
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

  // d/dx: the x differences of the four cell edges, interpolated in y then z; likewise y and z.
  const float dx0 = (v100 - v000) + ((v110 - v010) - (v100 - v000)) * f.y;
  const float dx1 = (v101 - v001) + ((v111 - v011) - (v101 - v001)) * f.y;
  const float dx = dx0 + (dx1 - dx0) * f.z;
  const float dy = (v10 - v00) + ((v11 - v01) - (v10 - v00)) * f.z;
  const float dz = v1 - v0;
  glm::vec3 gradient = glm::vec3(dx, dy, dz) / cellSize;
  if (outside > 0.0f) gradient += (p - q) / outside;
  return {v + outside, gradient};
}

glm::vec3 HeadDistanceField::gradient(glm::vec3 p) const {
  const glm::vec3 g = sample(p).gradient;
  const float len = glm::length(g);
  if (!(len > 0.0f)) return glm::vec3(0.0f, 1.0f, 0.0f);
  return g / len;
}

glm::vec3 HeadDistanceField::pushOutside(glm::vec3 p, float margin) const {
  const float overshoot = 1e-4f * mGrid.cellSize.x;
  float longestStep = 0.0f;
  glm::vec3 previous(0.0f);
  for (int iteration = 0; iteration < kPushIterations + kRescueIterations; ++iteration) {
    const Sample s = sample(p);
    if (s.distance >= margin) break;
    if (iteration == 0) longestStep = kMaxStepDepths * (margin - s.distance);
    const bool rescue = iteration >= kPushIterations;
    const float slope = glm::length(s.gradient);
    glm::vec3 direction = slope > 0.0f ? s.gradient / slope : glm::vec3(0.0f, 1.0f, 0.0f);
    if (rescue && glm::dot(direction, previous) < 0.0f) direction = previous;
    previous = direction;
    float step = (margin - s.distance) / std::max(slope, kMinSlope);
    if (!rescue) step = std::min(step, longestStep);
    p += (step + overshoot) * direction;
  }
  return p;
}

glm::vec3 HeadDistanceField::stepOutside(glm::vec3 p, float margin, glm::vec4& tangent) const {
  const Sample s = sample(p);
  tangent = glm::vec4(s.gradient, s.distance - glm::dot(s.gradient, p));
  if (s.distance >= margin) return p;
  const float slope = glm::length(s.gradient);
  const glm::vec3 direction = slope > 0.0f ? s.gradient / slope : glm::vec3(0.0f, 1.0f, 0.0f);
  const float step = std::min((margin - s.distance) / std::max(slope, kMinSlope), kMaxStepDepths * (margin - s.distance));
  return p + (step + 1e-4f * mGrid.cellSize.x) * direction;
}

} // namespace hs::compute
