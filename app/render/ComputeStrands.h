// Compute strands (StrandPrimitive::Compute): strand_raster.comp splats every render segment into
// per-pixel sums against a copy of the head's depth, in two phases (each pixel's nearest hair
// depth, then the sums weighted by depth behind it), and strand_resolve composites the sums over the
// head in a second rendering scope on the same attachments. One per renderer, over its batches.
#pragma once

#include <cstdint>
#include <optional>
#include <span>

#include <vulkan/vulkan.h>

#include "Buffer.h"
#include "ComputePipeline.h"
#include "DescriptorSet.h"
#include "GraphicsPipeline.h"
#include "Image.h"

namespace hs::app {

class ComputeStrands {
public:
  // A picture `width` x `height` drawn with the renderer's `camera` and `shading` uniforms. Throws
  // std::invalid_argument for a picture whose sums do not fit one storage binding (naming the size,
  // the limit and the largest picture it allows).
  ComputeStrands(const engine::Context& context, const engine::Buffer& camera, const engine::Buffer& shading,
                 std::uint32_t width, std::uint32_t height);

  // A batch's descriptor set: its render points and their LineAttributesGpu, read as texels.
  engine::DescriptorSet batchSet(const engine::Buffer& renderPoints, const engine::Buffer& lineAttributes) const;

  struct Batch {
    const engine::DescriptorSet* set; // batchSet()'s
    std::uint32_t renderPointCount;
    float widthScale; // StrandWidths::scale at the level
    float minPixels;  // StrandWidths::pixels at the level
  };
  // Recorded inside `target`'s rendering scope, the head drawn: ends the scope, splats every batch
  // at `level`, and composites the sums over the head in a scope that goes on with the same
  // attachments.
  void record(VkCommandBuffer cmd, const engine::OffscreenTarget& target, float level,
              std::span<const Batch> batches) const;

private:
  const engine::Context& mContext;
  const engine::Buffer& mCamera;
  const engine::Buffer& mShading;
  engine::Buffer mHeadDepth;   // a float per pixel
  engine::Buffer mPixels;      // kRasterPixelWords a pixel
  std::optional<engine::ComputePipeline> mRaster[2]; // the nearest depth, the sums
  engine::GraphicsPipeline mResolve;
  engine::DescriptorSet mResolveSet;
};

} // namespace hs::app
