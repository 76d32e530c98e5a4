// The GSFS field buffers; see ForceFieldBuffers.h. Sizes are checked against one storage binding
// before anything is allocated.
#include "ForceFieldBuffers.h"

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

engine::Buffer forceBuffer(const engine::Context& context, std::uint32_t cells) {
  const std::uint64_t bytes = std::uint64_t{cells} * sizeof(glm::vec4);
  engine::checkStorageRange(context, bytes, "force field cells");
  return engine::Buffer(context, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, engine::MemoryIntent::Device,
                        "force field cells");
}

} // namespace

ForceFieldBuffers::ForceFieldBuffers(const engine::Context& context, const gpu::GridGpu& gridIn,
                                     std::span<const gpu::ForceSegmentGpu> segmentsIn)
    : gridDesc(gridIn), cellCount(cellsOf(gridIn)), segmentCount(countOf(segmentsIn)),
      grid(engine::createDeviceBuffer(context, &gridIn, sizeof(gridIn), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                      "force field grid")),
      segments(segmentBuffer(context, segmentsIn)), forces(forceBuffer(context, cellCount)) {}

} // namespace hs::compute
