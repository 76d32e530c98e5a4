#include "HairBuffers.h"

#include <algorithm>

#include "Context.h"
#include "ScalpPatch.h"

namespace hs::compute {

namespace {
constexpr VkBufferUsageFlags kStorage = engine::kStorageUsage;


engine::Buffer working(const engine::Context& context, std::uint64_t bytes, const char* name) {
  // Check before allocating, so an oversized hairstyle fails with the limit's name, not out of memory.
  engine::checkStorageRange(context, bytes, name);
  // A hairstyle with no wisps (a bare head) still binds every buffer; no pass reads them.
  return engine::Buffer(context, std::max<std::uint64_t>(bytes, 16), kStorage, engine::MemoryIntent::Device, name);
}
// A device buffer holding `data` and room for `capacity` elements in all.
template <typename T>
engine::Buffer inputWithRoom(const engine::Context& context, const std::vector<T>& data, std::uint32_t capacity,
                             const char* name) {
  if (capacity <= data.size()) return engine::createStorageBuffer(context, data, name);
  std::vector<T> padded(capacity, T{});
  std::copy(data.begin(), data.end(), padded.begin());
  return engine::createStorageBuffer(context, padded, name);
}

std::uint32_t atLeast(std::uint32_t size, std::uint32_t capacity) { return std::max(size, capacity); }
} // namespace

HairBuffers::HairBuffers(const engine::Context& context, const HairLayout& layout, const ScalpPatch& scalp,
                         const HairCapacity& capacity)
    : wispCount(layout.wispCount()), strandCount(layout.strandCount()),
      renderPointCount(atLeast(layout.renderPointCount, capacity.renderPoints)),
      explicitStrands(!layout.explicitOffsets.empty()),
      patch([&] {
        const gpu::ScalpPatchGpu data = scalp.toGpu();
        return engine::createDeviceBuffer(context, &data, sizeof(data), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                          "scalp patch");
      }()),
      wisps(engine::createStorageBuffer(context, layout.wisps, "wisps")),
      controlPoints(inputWithRoom(context, layout.controlPoints, capacity.controlPoints, "control points")),
      strands(engine::createStorageBuffer(context, layout.strands, "strands")),
      roots(working(context, std::uint64_t{strandCount} * sizeof(gpu::StrandRootGpu), "strand roots")),
      frames(working(context,
                     std::uint64_t{atLeast(static_cast<std::uint32_t>(layout.controlPoints.size()), capacity.controlPoints)} *
                         sizeof(gpu::FrameGpu),
                     "skeleton frames")),
      strandPoints(working(context, std::uint64_t{atLeast(layout.strandPointCount, capacity.strandPoints)} * sizeof(glm::vec4),
                           "strand points")),
      strandRestLengths(working(context, std::uint64_t{atLeast(layout.strandPointCount, capacity.strandPoints)} * sizeof(float),
                                "strand rest lengths")),
      // One spare point: the line renderer reads each point's successor as a vertex attribute.
      renderPoints(working(context, (std::uint64_t{renderPointCount} + 1) * sizeof(glm::vec4), "render points")),
      levels(strandLevels(layout)), strandLevelOrder(engine::createStorageBuffer(context, levels.order, "strand level order")),
      explicitOffsets(engine::createStorageBuffer(
          context, layout.explicitOffsets.empty() ? std::vector<glm::vec4>(1, glm::vec4(0.0f)) : layout.explicitOffsets,
          "explicit strand offsets")) {}

std::uint64_t HairBuffers::deviceBytes() const {
  return patch.size() + wisps.size() + controlPoints.size() + strands.size() + roots.size() + frames.size() +
         strandPoints.size() + strandRestLengths.size() + renderPoints.size() + strandLevelOrder.size() + explicitOffsets.size();
}

std::vector<glm::vec4> HairBuffers::readRenderPoints(const engine::Context& context) const {
  std::vector<glm::vec4> points = engine::readBufferAs<glm::vec4>(context, renderPoints);
  points.resize(renderPointCount);
  return points;
}

} // namespace hs::compute
