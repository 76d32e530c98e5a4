// The device copy of a HeadDistanceField: its GridGpu as a uniform buffer and its corner values
// regrouped per cell, uploaded once. Separate from any pass so that every kernel that samples the
// head (render-point collision, strand formation, dynamics) binds the same two buffers at its own
// binding indices.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "Buffer.h"
#include "hair_shared.h"

namespace hs::engine {
class Context;
}

namespace hs::compute {

class HeadDistanceField;

// Each cell's eight corner values as two vec4: (v000, v100, v010, v110) and (v001, v101, v011,
// v111), cell (x, y, z) at 2 ((z * cellsY + y) * cellsX + x). A trilinear sample is then two texel
// fetches instead of eight (head_sdf.glsl), for 8x the bytes of the corner values.
std::vector<glm::vec4> headDistanceCells(const HeadDistanceField& field);

struct HeadDistanceBuffers {
  HeadDistanceBuffers(const engine::Context& context, const HeadDistanceField& field);
  // No head: a one-cell grid of distance 1 everywhere, for a pass that binds a head but is told not
  // to collide (its kernel never samples it).
  explicit HeadDistanceBuffers(const engine::Context& context);

  gpu::GridGpu gridInfo{}; // what `grid` holds, for host-side bookkeeping
  engine::Buffer grid;     // uniform GridGpu (bind as VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER)
  engine::Buffer cells;    // headDistanceCells(), read as vec4 texels (VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER)

  std::uint64_t deviceBytes() const { return grid.size() + cells.size(); }
};

} // namespace hs::compute
