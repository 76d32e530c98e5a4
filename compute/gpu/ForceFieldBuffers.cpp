// The GSFS field buffers and the host splat that fills them once per set of strokes; see
// ForceFieldBuffers.h. Sizes are checked against one storage binding before anything is allocated.
#include "ForceFieldBuffers.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include <glm/glm.hpp>

#include "Context.h"
#include "ForceField.h"

namespace hs::compute {
namespace {

std::uint32_t cellsOf(const gpu::GridGpu& grid) {
  const std::uint64_t cells = std::uint64_t{grid.cellsX} * grid.cellsY * grid.cellsZ;
  if (cells == 0 || cells > 0xffffffffu)
    throw std::invalid_argument("force field: expected between 1 and 2^32-1 cells, got " +
                                std::to_string(grid.cellsX) + "x" + std::to_string(grid.cellsY) + "x" +
                                std::to_string(grid.cellsZ));
  return static_cast<std::uint32_t>(cells);
}

std::uint32_t resolutionOf(const gpu::GridGpu& grid) { return std::max({grid.cellsX, grid.cellsY, grid.cellsZ}); }

// One force per cell, refused before allocation when it passes one storage binding, naming the
// scene field that sets its size and the largest value that fits.
engine::Buffer forceBuffer(const engine::Context& context, const gpu::GridGpu& grid, std::uint64_t cells) {
  const std::uint64_t bytes = cells * sizeof(glm::vec4);
  const std::uint64_t limit = context.limits().maxStorageBufferRange;
  if (bytes > limit) {
    const std::uint32_t resolution = resolutionOf(grid);
    // Cells grow as the cube of the resolution (the cells along the longest side).
    const auto fits = static_cast<std::uint32_t>(
        std::floor(resolution * std::cbrt(static_cast<double>(limit) / static_cast<double>(bytes))));
    throw std::invalid_argument("physics.fieldResolution " + std::to_string(resolution) + ": the force field cells need " +
                                std::to_string(bytes >> 20) + " MiB (" + std::to_string(cells) +
                                " cells) in one storage binding, over this device's maxStorageBufferRange of " +
                                std::to_string(limit >> 20) + " MiB (" + context.deviceName() + "); at most " +
                                std::to_string(fits) + " fits");
  }
  return engine::Buffer(context, bytes, engine::kStorageUsage, engine::MemoryIntent::Device, "force field cells");
}

// The entries, refused likewise: their count grows with the strokes' reach, not with a scene field.
engine::Buffer entryBuffer(const engine::Context& context, const gpu::GridGpu& grid,
                           const std::vector<gpu::ForceEntryGpu>& entries) {
  const std::uint64_t bytes = entries.size() * sizeof(gpu::ForceEntryGpu);
  const std::uint64_t limit = context.limits().maxStorageBufferRange;
  if (bytes > limit)
    throw std::invalid_argument("forceStrokes: the force field's " + std::to_string(entries.size()) +
                                " entries (every stroke's cells within physics.fieldFalloffCells of it, at "
                                "physics.fieldResolution " + std::to_string(resolutionOf(grid)) + ") need " +
                                std::to_string(bytes >> 20) + " MiB in one storage binding, over this device's "
                                "maxStorageBufferRange of " + std::to_string(limit >> 20) + " MiB (" +
                                context.deviceName() + "): fewer strokes of different timings, a lower "
                                "resolution or a smaller falloff fit");
  return engine::createStorageBuffer(context, entries, "force field entries");
}

} // namespace

std::vector<gpu::ForceGroupGpu> forceGroups(std::span<const gpu::ForceSegmentGpu> segments) {
  std::vector<gpu::ForceGroupGpu> groups;
  for (std::uint32_t i = 0; i < segments.size(); ++i) {
    const gpu::ForceSegmentGpu& s = segments[i];
    if (groups.empty() || groups.back().startTime != s.startTime || groups.back().duration != s.duration)
      groups.push_back({i, 0u, s.startTime, s.duration});
    ++groups.back().segmentCount;
  }
  return groups;
}

SparseForceField sparseForceField(const gpu::GridGpu& grid, std::span<const gpu::ForceSegmentGpu> segments,
                                  std::uint32_t falloffCells) {
  if (falloffCells > kMaxForceFalloffCells)
    throw std::invalid_argument("force field falloff: expected an integer in [0, " +
                                std::to_string(kMaxForceFalloffCells) + "] cells, got " + std::to_string(falloffCells));
  const std::uint32_t cellCount = cellsOf(grid);
  SparseForceField field;
  field.groups = forceGroups(segments);
  const glm::vec3 origin(grid.origin);
  const glm::vec3 size(grid.cellSize);
  const glm::ivec3 cells(static_cast<int>(grid.cellsX), static_cast<int>(grid.cellsY), static_cast<int>(grid.cellsZ));
  const int falloff = static_cast<int>(falloffCells);

  // Each group's contributions, sorted by cell (stably: segment order within a cell) and summed.
  struct Contribution {
    std::uint32_t cell;
    glm::vec3 force;
  };
  std::vector<Contribution> contributions;
  std::vector<std::uint32_t> entryCells;
  std::vector<gpu::ForceEntryGpu> byGroup;
  std::vector<std::uint32_t> starts(std::size_t{cellCount} + 1, 0u);
  for (std::uint32_t g = 0; g < field.groups.size(); ++g) {
    const gpu::ForceGroupGpu& group = field.groups[g];
    contributions.clear();
    for (std::uint32_t i = group.firstSegment; i < group.firstSegment + group.segmentCount; ++i) {
      const gpu::ForceSegmentGpu& s = segments[i];
      const glm::vec3 direction = glm::vec3(s.end) - glm::vec3(s.start);
      if (glm::dot(direction, direction) == 0.0f) continue;
      const glm::vec3 rel = (0.5f * (glm::vec3(s.start) + glm::vec3(s.end)) - origin) / size;
      // A midpoint outside the grid belongs to no cell (liftForceStroke never makes one).
      if (!(rel.x >= 0.0f && rel.y >= 0.0f && rel.z >= 0.0f && rel.x < static_cast<float>(cells.x) &&
            rel.y < static_cast<float>(cells.y) && rel.z < static_cast<float>(cells.z)))
        continue;
      const glm::ivec3 home = glm::min(glm::ivec3(rel), cells - glm::ivec3(1));
      const glm::vec3 unit = direction / std::sqrt(glm::dot(direction, direction));
      const glm::ivec3 lo = glm::max(home - falloff, glm::ivec3(0));
      const glm::ivec3 hi = glm::min(home + falloff, cells - glm::ivec3(1));
      for (int z = lo.z; z <= hi.z; ++z)
        for (int y = lo.y; y <= hi.y; ++y)
          for (int x = lo.x; x <= hi.x; ++x) {
            const int d = std::max({std::abs(x - home.x), std::abs(y - home.y), std::abs(z - home.z)});
            const float weight = 1.0f - static_cast<float>(d) / static_cast<float>(falloff + 1);
            const auto cell = static_cast<std::uint32_t>((z * cells.y + y) * cells.x + x);
            contributions.push_back({cell, (weight * s.strength) * unit});
          }
    }
    std::stable_sort(contributions.begin(), contributions.end(),
                     [](const Contribution& a, const Contribution& b) { return a.cell < b.cell; });
    for (std::size_t k = 0; k < contributions.size();) {
      const std::uint32_t cell = contributions[k].cell;
      glm::vec3 force(0.0f);
      for (; k < contributions.size() && contributions[k].cell == cell; ++k) force += contributions[k].force;
      entryCells.push_back(cell);
      byGroup.push_back({force.x, force.y, force.z, g});
      ++starts[cell + 1];
    }
  }
  if (byGroup.size() > 0xffffffffu)
    throw std::invalid_argument("forceStrokes: the force field needs " + std::to_string(byGroup.size()) +
                                " entries, over 2^32-1");
  for (std::size_t c = 0; c < cellCount; ++c) starts[c + 1] += starts[c];
  // Placed by cell; within a cell in the order appended, which is group order.
  field.entries.resize(byGroup.size());
  std::vector<std::uint32_t> next(starts.begin(), starts.end() - 1);
  for (std::size_t k = 0; k < byGroup.size(); ++k) field.entries[next[entryCells[k]]++] = byGroup[k];
  field.cellStarts = std::move(starts);
  return field;
}

ForceFieldBuffers::ForceFieldBuffers(const engine::Context& context, const gpu::GridGpu& gridIn,
                                     const SparseForceField& field)
    : gridDesc(gridIn), cellCount(cellsOf(gridIn)), groupCount(static_cast<std::uint32_t>(field.groups.size())),
      entryCount(static_cast<std::uint32_t>(field.entries.size())),
      grid(engine::createDeviceBuffer(context, &gridIn, sizeof(gridIn), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                      "force field grid")),
      groups(engine::createStorageBuffer(context, field.groups, "force stroke groups")),
      cellStarts(engine::createStorageBuffer(context, field.cellStarts, "force field cell starts")),
      entries(entryBuffer(context, gridIn, field.entries)),
      forces(forceBuffer(context, gridIn, cellCount)) {
  if (field.cellStarts.size() != std::size_t{cellCount} + 1)
    throw std::invalid_argument("force field: expected " + std::to_string(cellCount + 1) + " cell starts, got " +
                                std::to_string(field.cellStarts.size()));
}

} // namespace hs::compute
