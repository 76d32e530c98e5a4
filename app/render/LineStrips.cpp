#include "LineStrips.h"

#include <algorithm>
#include <cstddef>

#include <glm/glm.hpp>

#include "HairBuffers.h"
#include "HairLayout.h"
#include "LineDetail.h"
#include "StrandLevels.h"
#include "hair_shared.h"
#include "spirv/line_indices_comp.h"

namespace hs::app {

namespace {
// Line vertices: the render point, its successor in the same buffer (binding 1 starts one point
// later), and the point's LineAttributesGpu.
const VkVertexInputBindingDescription kVertexBindings[] = {
    {0, sizeof(glm::vec4), VK_VERTEX_INPUT_RATE_VERTEX},
    {1, sizeof(glm::vec4), VK_VERTEX_INPUT_RATE_VERTEX},
    {2, sizeof(gpu::LineAttributesGpu), VK_VERTEX_INPUT_RATE_VERTEX}};
const VkVertexInputAttributeDescription kVertexAttributes[] = {
    {0, 0, VK_FORMAT_R32G32B32A32_SFLOAT, 0},
    {1, 1, VK_FORMAT_R32G32B32A32_SFLOAT, 0},
    {2, 2, VK_FORMAT_R32_SFLOAT, offsetof(gpu::LineAttributesGpu, along)},
    {3, 2, VK_FORMAT_R32_UINT, offsetof(gpu::LineAttributesGpu, strand)}};
} // namespace

std::span<const VkVertexInputBindingDescription> lineVertexBindings() { return kVertexBindings; }
std::span<const VkVertexInputAttributeDescription> lineVertexAttributes() { return kVertexAttributes; }

namespace {

constexpr std::uint32_t kGroup = 64; // line_indices.comp's local_size_x

// line_indices.comp: the render points read as texels (lavapipe fetches those 8 invocations at a
// time), the strands, their slots among the strips in level order, the strips it writes.
const engine::BufferBinding kBindings[] = {
    {gpu::kBindingRenderCamera, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER},
    {gpu::kBindingRenderPointsIn, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, VK_FORMAT_R32G32B32A32_SFLOAT},
    {gpu::kBindingRenderStrands, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
    {gpu::kBindingLineLevelSlots, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
    {gpu::kBindingLineIndices, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
    {gpu::kBindingLineEnds, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}};

// Every strand's strip in the layout's order, then in levels.order; the level-order strips' start,
// each one's end, and each one's strand and slot.
struct StaticStrips {
  std::vector<std::uint32_t> indices;
  std::uint32_t levelStart = 0;
  std::vector<std::uint32_t> levelEnd;
  std::vector<glm::uvec2> levelSlots;
};

StaticStrips staticStrips(const compute::HairLayout& layout, const compute::StrandLevels& levels) {
  StaticStrips out;
  out.indices.reserve(2 * (layout.renderPointCount + layout.strands.size()));
  const auto strip = [&](const gpu::StrandGpu& strand) {
    for (std::uint32_t i = 0; i < strand.renderPointCount; ++i) out.indices.push_back(strand.firstRenderPoint + i);
    out.indices.push_back(kRestartIndex);
  };
  for (const gpu::StrandGpu& strand : layout.strands) strip(strand);
  out.levelStart = static_cast<std::uint32_t>(out.indices.size());
  out.levelEnd.reserve(layout.strands.size());
  out.levelSlots.reserve(layout.strands.size());
  for (std::uint32_t s : levels.order) {
    out.levelSlots.emplace_back(s, static_cast<std::uint32_t>(out.indices.size()) - out.levelStart);
    strip(layout.strands[s]);
    out.levelEnd.push_back(static_cast<std::uint32_t>(out.indices.size()) - out.levelStart);
  }
  if (out.indices.empty()) out.indices.push_back(kRestartIndex); // a bare head still binds a buffer
  return out;
}

} // namespace

std::vector<gpu::LineAttributesGpu> lineAttributes(const compute::HairLayout& layout, std::uint32_t firstStrand,
                                                   const compute::StrandLevels& levels) {
  std::vector<gpu::LineAttributesGpu> attributes(std::max<std::size_t>(layout.renderPointCount, 1));
  for (std::size_t s = 0; s < layout.strands.size(); ++s) {
    const gpu::StrandGpu& strand = layout.strands[s];
    for (std::uint32_t i = 0; i < strand.renderPointCount; ++i) {
      // The last point is exactly 1: it starts no segment.
      const float along = strand.renderPointCount > 1 ? static_cast<float>(i) / static_cast<float>(strand.renderPointCount - 1) : 1.0f;
      attributes[strand.firstRenderPoint + i] = {along, firstStrand + static_cast<std::uint32_t>(s), levels.key[s], 0};
    }
  }
  return attributes;
}

engine::ComputePipeline lineStripPipeline(const engine::Context& context) {
  return engine::ComputePipeline(context, line_indices_comp_spv, kBindings,
                                 static_cast<std::uint32_t>(sizeof(gpu::LineIndicesPush)));
}

LineStrips::LineStrips(const engine::Context& context, const compute::HairLayout& layout,
                       const compute::StrandLevels& levels, const compute::HairBuffers& buffers,
                       const engine::Buffer& camera, const engine::ComputePipeline* rewrite)
    : mContext(context), mLevels(levels) {
  StaticStrips strips = staticStrips(layout, levels);
  mIndices = engine::createDeviceBuffer(context, std::span<const std::uint32_t>(strips.indices),
                                        VK_BUFFER_USAGE_INDEX_BUFFER_BIT | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                        "hair line indices");
  mLevelStart = strips.levelStart;
  mLevelEnd = std::move(strips.levelEnd);
  if (!rewrite || layout.strands.empty()) return;
  mLevelSlots.emplace(engine::createDeviceBuffer(context, std::span<const glm::uvec2>(strips.levelSlots),
                                                 VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "hair line level slots"));
  // Every strip starts holding all its render points, its restart after them.
  std::vector<std::uint32_t> ends;
  ends.reserve(2 * layout.strands.size());
  for (const gpu::StrandGpu& strand : layout.strands) ends.push_back(strand.renderPointCount);
  for (std::uint32_t s : levels.order) ends.push_back(layout.strands[s].renderPointCount);
  mEnds.emplace(engine::createDeviceBuffer(context, std::span<const std::uint32_t>(ends),
                                           VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "hair line ends"));
  mRewrite.emplace(context, rewrite->setLayout(),
                   std::initializer_list<engine::BoundBuffer>{{kBindings[0], &camera},
                                                              {kBindings[1], &buffers.renderPoints},
                                                              {kBindings[2], &buffers.strands},
                                                              {kBindings[3], &*mLevelSlots},
                                                              {kBindings[4], &mIndices},
                                                              {kBindings[5], &*mEnds}});
}

void LineStrips::recordRewrite(VkCommandBuffer cmd, const engine::ComputePipeline& pipeline, float level,
                               float tolerancePixels, const LineOccluder& occluder) const {
  if (!mRewrite) return;
  const bool whole = level >= 1.0f;
  const std::uint32_t strands = whole ? static_cast<std::uint32_t>(mLevels.order.size()) : mLevels.drawnAt(level);
  if (strands == 0) return;
  const VkDescriptorSet set = mRewrite->handle();
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.layout(), 0, 1, &set, 0, nullptr);
  const gpu::LineIndicesPush push{strands,
                                  mLevelStart,
                                  tolerancePixels,
                                  whole ? 0u : 1u,
                                  glm::vec4(occluder.scale, occluder.active ? 1.0f : 0.0f),
                                  glm::vec4(occluder.offset, 0.0f),
                                  glm::vec4(occluder.eye, 1.0f),
                                  whole ? 0u : static_cast<std::uint32_t>(mLevels.order.size()),
                                  0u,
                                  0u,
                                  0u};
  vkCmdPushConstants(cmd, pipeline.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
  vkCmdDispatch(cmd, engine::divideRoundUp(strands, kGroup), 1, 1);
}

void LineStrips::recordDraw(VkCommandBuffer cmd, float level) const {
  const std::uint32_t drawn = mLevels.drawnAt(level);
  if (drawn == 0) return;
  vkCmdBindIndexBuffer(cmd, mIndices.handle(), 0, VK_INDEX_TYPE_UINT32);
  if (level >= 1.0f)
    vkCmdDrawIndexed(cmd, mLevelStart, 1, 0, 0, 0);
  else
    vkCmdDrawIndexed(cmd, mLevelEnd[drawn - 1], 1, mLevelStart, 0, 0);
}

std::vector<std::uint32_t> LineStrips::read() const { return engine::readBufferAs<std::uint32_t>(mContext, mIndices); }

std::uint64_t LineStrips::segments(float level) const {
  const std::uint32_t drawn = mLevels.drawnAt(level);
  if (drawn == 0) return 0;
  const std::vector<std::uint32_t> indices = read();
  const std::size_t first = level >= 1.0f ? 0 : mLevelStart;
  const std::size_t end = level >= 1.0f ? mLevelStart : mLevelStart + mLevelEnd[drawn - 1];
  std::uint64_t count = 0;
  for (std::size_t i = first; i + 1 < end; ++i) count += indices[i] != kRestartIndex && indices[i + 1] != kRestartIndex;
  return count;
}

} // namespace hs::app
