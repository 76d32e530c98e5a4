// The device buffers of the GSFS force field: the grid (uniform), the stroke groups, each group's
// field at full strength where it reaches (splatted once on the host, sparseForceField), and one
// force per cell, written every frame by ForceFieldPass and read by the dynamics kernel through
// force_field.glsl.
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

// Every stroke group's field at full strength, kept only where it reaches. A segment whose midpoint
// lies in its home cell reaches the cells within `falloffCells` of it (Chebyshev distance d, weight
// 1 - d / (falloffCells + 1)) with weight * strength * its direction; a group's force at a cell is
// the sum over its segments in segment order. cellStarts holds cellCount + 1 offsets: cell c's
// entries are entries[cellStarts[c] .. cellStarts[c + 1]), their groups ascending. A frame then
// costs the cells and their entries (force_field.comp), where a dense field per group would cost
// the cells times the groups in time and memory (500 strokes of different timings around the demo's
// head on a 32-cell grid: 145 MiB, past lavapipe's 128 MiB binding). Throws std::invalid_argument
// for a falloff over kMaxForceFalloffCells or a grid with no cells.
struct SparseForceField {
  std::vector<gpu::ForceGroupGpu> groups;
  std::vector<std::uint32_t> cellStarts;
  std::vector<gpu::ForceEntryGpu> entries;
};
SparseForceField sparseForceField(const gpu::GridGpu& grid, std::span<const gpu::ForceSegmentGpu> segments,
                                  std::uint32_t falloffCells);

struct ForceFieldBuffers {
  // Throws engine errors naming the buffer, the scene fields that size it and the device's limit for
  // entries or cells too many for one storage binding.
  ForceFieldBuffers(const engine::Context& context, const gpu::GridGpu& grid, const SparseForceField& field);

  gpu::GridGpu gridDesc;
  std::uint32_t cellCount;
  std::uint32_t groupCount;
  std::uint32_t entryCount;
  engine::Buffer grid;       // uniform GridGpu
  engine::Buffer groups;     // ForceGroupGpu[max(groupCount, 1)]
  engine::Buffer cellStarts; // uint[cellCount + 1]
  engine::Buffer entries;    // ForceEntryGpu[max(entryCount, 1)]
  engine::Buffer forces;     // vec4[cellCount], xyz acceleration
};

} // namespace hs::compute
