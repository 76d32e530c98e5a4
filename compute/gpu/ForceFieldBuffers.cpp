// The GSFS field buffers; see ForceFieldBuffers.h. Sizes are checked against one storage binding
// before anything is allocated.
#include "ForceFieldBuffers.h"

#include <algorithm>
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

engine::Buffer segmentBuffer(const engine::Context& context, std::span<const gpu::ForceSegmentGpu> segments) {
  // A binding needs at least one element even when no stroke has been drawn.
  const gpu::ForceSegmentGpu none{};
  const std::span<const gpu::ForceSegmentGpu> data = segments.empty() ? std::span(&none, 1) : segments;
  engine::checkStorageRange(context, data.size_bytes(), "force segments");
  return engine::createDeviceBuffer(context, data, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "force segments");
}

engine::Buffer groupBuffer(const engine::Context& context, std::span<const gpu::ForceSegmentGpu> segments) {
  const std::vector<gpu::ForceGroupGpu> groups = forceGroups(segments);
  const gpu::ForceGroupGpu none{};
  const std::span<const gpu::ForceGroupGpu> data = groups.empty() ? std::span(&none, 1) : std::span(groups);
  engine::checkStorageRange(context, data.size_bytes(), "force stroke groups");
  return engine::createDeviceBuffer(context, data, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "force stroke groups");
}

engine::Buffer forceBuffer(const engine::Context& context, std::uint64_t elements, const char* name) {
  const std::uint64_t bytes = elements * sizeof(glm::vec4);
  engine::checkStorageRange(context, bytes, name);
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
    : gridDesc(gridIn), cellCount(cellsOf(gridIn)), segmentCount(countOf(segmentsIn)),
      groupCount(static_cast<std::uint32_t>(forceGroups(segmentsIn).size())),
      grid(engine::createDeviceBuffer(context, &gridIn, sizeof(gridIn), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                      "force field grid")),
      segments(segmentBuffer(context, segmentsIn)), groups(groupBuffer(context, segmentsIn)),
      groupForces(forceBuffer(context, std::uint64_t{cellCount} * std::max(groupCount, 1u), "force stroke fields")),
      forces(forceBuffer(context, cellCount, "force field cells")) {}

} // namespace hs::compute
