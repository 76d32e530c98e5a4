// The GSFS field buffers; see ForceFieldBuffers.h. Sizes are checked against one storage binding
// before anything is allocated.
#include "ForceFieldBuffers.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <glm/glm.hpp>

#include "Context.h"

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

std::uint32_t countOf(std::span<const gpu::ForceSegmentGpu> segments) {
  if (segments.size() > 0xffffffffu)
    throw std::invalid_argument("force field: too many segments (" + std::to_string(segments.size()) + ")");
  return static_cast<std::uint32_t>(segments.size());
}

// A vec4 per cell for each of `layers` fields (stroke groups, or 1), refused before allocation when
// it passes one storage binding, naming the scene field that sets its size and what would fit.
engine::Buffer forceBuffer(const engine::Context& context, const gpu::GridGpu& grid, std::uint64_t cells,
                           std::uint64_t layers, const char* name) {
  const std::uint64_t bytes = cells * layers * sizeof(glm::vec4);
  const std::uint64_t limit = context.limits().maxStorageBufferRange;
  if (bytes > limit) {
    const std::uint32_t resolution = std::max({grid.cellsX, grid.cellsY, grid.cellsZ});
    // Cells grow as the cube of the resolution (the cells along the longest side).
    const auto fits = static_cast<std::uint32_t>(
        std::floor(resolution * std::cbrt(static_cast<double>(limit) / static_cast<double>(bytes))));
    throw std::invalid_argument("physics.fieldResolution " + std::to_string(resolution) + ": the " + name + " need " +
                                std::to_string(bytes >> 20) + " MiB (" + std::to_string(cells) + " cells x " +
                                std::to_string(layers) + " stroke timing" + (layers == 1 ? "" : "s") +
                                ") in one storage binding, over this device's maxStorageBufferRange of " +
                                std::to_string(limit >> 20) + " MiB (" + context.deviceName() + "); about " +
                                std::to_string(fits) + " fits with these force strokes");
  }
  return engine::Buffer(context, bytes, engine::kStorageUsage, engine::MemoryIntent::Device, name);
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

ForceFieldBuffers::ForceFieldBuffers(const engine::Context& context, const gpu::GridGpu& gridIn,
                                     std::span<const gpu::ForceSegmentGpu> segmentsIn)
    : ForceFieldBuffers(context, gridIn, segmentsIn, forceGroups(segmentsIn)) {}

// An empty list of segments or groups (no stroke drawn) still gets one element to bind
// (createStorageBuffer).
ForceFieldBuffers::ForceFieldBuffers(const engine::Context& context, const gpu::GridGpu& gridIn,
                                     std::span<const gpu::ForceSegmentGpu> segmentsIn,
                                     const std::vector<gpu::ForceGroupGpu>& groupList)
    : gridDesc(gridIn), cellCount(cellsOf(gridIn)), segmentCount(countOf(segmentsIn)),
      groupCount(static_cast<std::uint32_t>(groupList.size())),
      grid(engine::createDeviceBuffer(context, &gridIn, sizeof(gridIn), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                      "force field grid")),
      segments(engine::createStorageBuffer(
          context, std::vector<gpu::ForceSegmentGpu>(segmentsIn.begin(), segmentsIn.end()), "force segments")),
      groups(engine::createStorageBuffer(context, groupList, "force stroke groups")),
      groupForces(forceBuffer(context, gridIn, cellCount, std::max(groupCount, 1u), "force stroke fields")),
      forces(forceBuffer(context, gridIn, cellCount, 1, "force field cells")) {}

} // namespace hs::compute
