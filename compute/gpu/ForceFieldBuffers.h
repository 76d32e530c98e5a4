// The device buffers of the GSFS force field: the grid (uniform), every stroke's segments
// concatenated and their groups (uploaded once, at input time), each group's field at full strength
// (splatted once), and one force per cell, written every frame by ForceFieldPass and read by the
// dynamics kernel through force_field.glsl.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "Buffer.h"
#include "hair_shared.h"

namespace hs::engine {
class Context;
}

namespace hs::compute {

// The runs of consecutive segments with the same startTime and duration (each stroke is one).
std::vector<gpu::ForceGroupGpu> forceGroups(std::span<const gpu::ForceSegmentGpu> segments);

struct ForceFieldBuffers {
  // Throws std::invalid_argument for a grid with no cells, and engine errors (naming the buffer and
  // the limit) for a field too large for one storage binding (the groups' fields take cells x
  // groups x 16 bytes).
  ForceFieldBuffers(const engine::Context& context, const gpu::GridGpu& grid,
                    std::span<const gpu::ForceSegmentGpu> segments);

  gpu::GridGpu gridDesc;
  std::uint32_t cellCount;
  std::uint32_t segmentCount;
  std::uint32_t groupCount;
  engine::Buffer grid;     // uniform GridGpu
  engine::Buffer segments; // ForceSegmentGpu[max(segmentCount, 1)]
  engine::Buffer groups;   // ForceGroupGpu[max(groupCount, 1)]
  engine::Buffer groupForces; // vec4[cellCount * max(groupCount, 1)]: group g's field at cell c is [g * cellCount + c]
  engine::Buffer forces;   // vec4[cellCount], xyz acceleration

private:
  ForceFieldBuffers(const engine::Context& context, const gpu::GridGpu& grid,
                    std::span<const gpu::ForceSegmentGpu> segments, const std::vector<gpu::ForceGroupGpu>& groupList);
};

} // namespace hs::compute
