// A debug view of the GSFS force field: one arrow per grid cell with a non-zero force, drawn
// straight from the field's device buffers (no readback) in one instanced draw, instance = cell
// (field_arrows.vert). It draws inside a HairRenderer's rendering scope, through the overlay of
// HairRenderer::record(), after the hair: depth-tested against the head and hair, not writing depth.
// record() only records; the caller's compute-to-render barrier (engine::computeToRender) before the render covers the forces.
#pragma once

#include <cstdint>
#include <span>

#include <vulkan/vulkan.h>

#include "DescriptorSet.h"
#include "GraphicsPipeline.h"
#include "field_arrow_bindings.glsl"

namespace hs::compute {
struct ForceFieldBuffers;
}

namespace hs::app {

class HairRenderer;

class FieldArrowRenderer {
public:
  // Arrows are drawn into `renderer`'s target with its camera. `maxStrength`: the acceleration
  // drawn 1.5 cells long and fully red (e.g. maxStrength() of the field's segments); a value <= 0
  // (no strokes) falls back to 1.
  FieldArrowRenderer(const engine::Context& context, const HairRenderer& renderer,
                     const compute::ForceFieldBuffers& field, float maxStrength);

  // The largest |strength| among `segments`; 0 for none.
  static float maxStrength(std::span<const gpu::ForceSegmentGpu> segments);

  // Call inside the renderer's rendering scope (HairRenderer::record's overlay).
  void record(VkCommandBuffer cmd) const;

private:
  std::uint32_t mCellCount;
  gpu::FieldArrowPush mPush;
  engine::GraphicsPipeline mPipeline;
  engine::DescriptorSet mSet;
};

} // namespace hs::app
