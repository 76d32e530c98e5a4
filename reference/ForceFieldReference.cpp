// CPU twin of force_field.comp and force_field.glsl; see ForceFieldReference.h.
#include "ForceFieldReference.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace hs::compute::reference {
namespace {

bool insideCells(glm::vec3 rel, const gpu::GridGpu& grid) {
  return rel.x >= 0.0f && rel.y >= 0.0f && rel.z >= 0.0f && rel.x < static_cast<float>(grid.cellsX) &&
         rel.y < static_cast<float>(grid.cellsY) && rel.z < static_cast<float>(grid.cellsZ);
}

} // namespace

float forceTimeFactor(const gpu::ForceSegmentGpu& segment, float time) {
  if (time < segment.startTime) return 0.0f;
  if (segment.duration > 0.0f) return std::max(0.0f, 1.0f - (time - segment.startTime) / segment.duration);
  return 1.0f;
}

std::vector<glm::vec4> forceField(const gpu::GridGpu& grid, std::span<const gpu::ForceSegmentGpu> segments,
                                  float time, std::uint32_t falloffCells) {
  const std::size_t cellCount = std::size_t{grid.cellsX} * grid.cellsY * grid.cellsZ;
  std::vector<glm::vec4> forces(cellCount, glm::vec4(0.0f));
  const glm::vec3 origin(grid.origin);
  const glm::vec3 size(grid.cellSize);
  const glm::ivec3 cells(static_cast<int>(grid.cellsX), static_cast<int>(grid.cellsY), static_cast<int>(grid.cellsZ));
  const int falloff = static_cast<int>(falloffCells);

  // Each segment's home cell, once; the kernel recomputes it per cell, with the same operations.
  struct Home {
    bool valid;
    glm::ivec3 cell;
    glm::vec3 unitDirection;
  };
  std::vector<Home> homes;
  homes.reserve(segments.size());
  for (const gpu::ForceSegmentGpu& s : segments) {
    const glm::vec3 direction = glm::vec3(s.end) - glm::vec3(s.start);
    Home h{false, glm::ivec3(0), glm::vec3(0.0f)};
    if (glm::dot(direction, direction) != 0.0f) {
      const glm::vec3 mid = 0.5f * (glm::vec3(s.start) + glm::vec3(s.end));
      const glm::vec3 rel = (mid - origin) / size;
      if (insideCells(rel, grid)) {
        h.valid = true;
        h.cell = glm::min(glm::ivec3(rel), cells - glm::ivec3(1));
        h.unitDirection = direction / std::sqrt(glm::dot(direction, direction));
      }
    }
    homes.push_back(h);
  }

  for (int z = 0; z < cells.z; ++z)
    for (int y = 0; y < cells.y; ++y)
      for (int x = 0; x < cells.x; ++x) {
        glm::vec3 force(0.0f);
        for (std::size_t i = 0; i < segments.size(); ++i) {
          const Home& h = homes[i];
          if (!h.valid) continue;
          const int d = std::max({std::abs(x - h.cell.x), std::abs(y - h.cell.y), std::abs(z - h.cell.z)});
          if (d > falloff) continue;
          const float tf = forceTimeFactor(segments[i], time);
          if (tf == 0.0f) continue;
          const float weight = 1.0f - static_cast<float>(d) / static_cast<float>(falloff + 1);
          force += (weight * tf * segments[i].strength) * h.unitDirection;
        }
        const std::size_t index =
            (static_cast<std::size_t>(z) * grid.cellsY + static_cast<std::size_t>(y)) * grid.cellsX +
            static_cast<std::size_t>(x);
        forces[index] = glm::vec4(force, 0.0f);
      }
  return forces;
}

glm::vec3 fieldForce(const gpu::GridGpu& grid, std::span<const glm::vec4> forces, glm::vec3 p) {
  const glm::vec3 rel = (p - glm::vec3(grid.origin)) / glm::vec3(grid.cellSize);
  if (!insideCells(rel, grid)) return glm::vec3(0.0f);
  const glm::uvec3 c = glm::min(glm::uvec3(rel), glm::uvec3(grid.cellsX, grid.cellsY, grid.cellsZ) - glm::uvec3(1u));
  const std::size_t index = (std::size_t{c.z} * grid.cellsY + c.y) * grid.cellsX + c.x;
  return glm::vec3(forces[index]);
}

} // namespace hs::compute::reference
