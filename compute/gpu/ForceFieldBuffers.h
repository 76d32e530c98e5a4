// The device buffers of the GSFS force field: the grid (uniform), every stroke's segments
// concatenated (uploaded once, at input time) and one force per cell, written by ForceFieldPass
// and read by the dynamics kernel through force_field.glsl.
#pragma once

#include <cstdint>
#include <span>

#include "Buffer.h"
#include "hair_shared.h"

namespace hs::engine {
class Context;
}

namespace hs::compute {

struct ForceFieldBuffers {
  // Throws std::invalid_argument for a grid with no cells, and engine errors (naming the buffer and
  // the limit) for a field too large for one storage binding.
  ForceFieldBuffers(const engine::Context& context, const gpu::GridGpu& grid,
                    std::span<const gpu::ForceSegmentGpu> segments);

  gpu::GridGpu gridDesc;
  std::uint32_t cellCount;
  std::uint32_t segmentCount;
  engine::Buffer grid;     // uniform GridGpu
  engine::Buffer segments; // ForceSegmentGpu[max(segmentCount, 1)]
  engine::Buffer forces;   // vec4[cellCount], xyz acceleration
};

} // namespace hs::compute
