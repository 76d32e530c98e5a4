// A batch's line strips on the device, as lines draw it (HairRenderer): one indexed line strip per
// strand, restarted between strands, every strand in the layout's order (full density: the same
// picture however the hair is split into batches) and then in level-of-detail order (a level
// draws a prefix of that). Each strip takes a slot of renderPointCount + 1 indices. They start
// with every render point; with the pipeline of line_indices.comp, recordRewrite() rewrites the
// strips a picture draws with the render points it needs (LineDetail.h), padding each with
// restarts only from its new end to where the last rewrite's began (each strip's end is kept).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include <vulkan/vulkan.h>

#include "Buffer.h"
#include "ComputePipeline.h"
#include "DescriptorSet.h"
#include "LineDetail.h"
#include "hair_shared.h"

namespace hs::compute {
struct HairBuffers;
struct HairLayout;
struct StrandLevels;
} // namespace hs::compute

namespace hs::app {

// Every render point's place along its strand, the strand's index in the whole hairstyle (the
// batch's first strand is `firstStrand`) and its level-of-detail key: the line vertices' attributes,
// which the compute rasterizer reads too.
std::vector<gpu::LineAttributesGpu> lineAttributes(const compute::HairLayout& layout, std::uint32_t firstStrand,
                                                   const compute::StrandLevels& levels);

// The line pipeline's vertex input: the render point, its successor in the same buffer (binding 1
// bound one point later) and the point's LineAttributesGpu.
std::span<const VkVertexInputBindingDescription> lineVertexBindings();
std::span<const VkVertexInputAttributeDescription> lineVertexAttributes();

// line_indices.comp's pipeline, built once per renderer and shared by its batches' strips.
engine::ComputePipeline lineStripPipeline(const engine::Context& context);

class LineStrips {
public:
  // `camera`: the uniform CameraGpu the pictures are drawn with. `rewrite`: line_indices.comp's
  // pipeline, or nullptr for strips that always hold every point.
  LineStrips(const engine::Context& context, const compute::HairLayout& layout, const compute::StrandLevels& levels,
             const compute::HairBuffers& buffers, const engine::Buffer& camera,
             const engine::ComputePipeline* rewrite);

  // Dispatches line_indices.comp (its pipeline bound) over the strips a picture at `level` draws:
  // every strand's in layout order at full density, the level's prefix of the level order below,
  // leaving out the segments at their ends that `occluder` hides. The caller orders it after the
  // render points' writes and before the draw.
  void recordRewrite(VkCommandBuffer cmd, const engine::ComputePipeline& pipeline, float level,
                     float tolerancePixels, const LineOccluder& occluder) const;
  // Binds the index buffer and draws the strips of a picture at `level`.
  void recordDraw(VkCommandBuffer cmd, float level) const;
  // The whole index buffer (waits for the device; for tests and studies).
  std::vector<std::uint32_t> read() const;
  // The line segments the strips of a picture at `level` hold as the last rewrite left them (waits
  // for the device; for studies).
  std::uint64_t segments(float level) const;

private:
  const engine::Context& mContext;
  const compute::StrandLevels& mLevels;
  engine::Buffer mIndices;                      // strips in layout order, then in levels.order
  std::uint32_t mLevelStart = 0;                // where the strips in levels.order start
  std::vector<std::uint32_t> mLevelEnd;         // their indices through each strand of levels.order
  std::optional<engine::Buffer> mLevelSlots;    // per strand in level order: the strand, its slot
  std::optional<engine::Buffer> mEnds;          // per strip, both orders: where its restarts start
  std::optional<engine::DescriptorSet> mRewrite; // line_indices.comp's set
};

} // namespace hs::app
