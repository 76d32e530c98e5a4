#include "FieldArrowRenderer.h"

#include <algorithm>
#include <cmath>

#include "ForceFieldBuffers.h"
#include "HairRenderer.h"
#include "Image.h"
#include "spirv/field_arrows_frag.h"
#include "spirv/field_arrows_vert.h"

namespace hs::app {

namespace {

// Indices from shaders/include/field_arrow_bindings.glsl, the same file the shader includes.
const engine::BufferBinding kArrowBindings[] = {{gpu::kBindingArrowCamera, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER},
                                                {gpu::kBindingArrowGrid, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER},
                                                {gpu::kBindingArrowForces, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}};

constexpr float kStrongestArrowCells = 1.5f;
constexpr float kShaftWidthPixels = 2.0f;

engine::GraphicsPipelineDesc arrowDesc(VkSampleCountFlagBits samples) {
  engine::GraphicsPipelineDesc desc =
      engine::OffscreenTarget::pipelineDesc(field_arrows_vert_spv, field_arrows_frag_spv, kArrowBindings, samples);
  desc.pushConstantBytes = sizeof(gpu::FieldArrowPush);
  desc.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  desc.depthWrite = false; // tested against the head and hair, hiding nothing drawn later
  return desc;
}

gpu::FieldArrowPush pushFor(const gpu::GridGpu& grid, float maxStrength) {
  const float strongest = maxStrength > 0.0f && std::isfinite(maxStrength) ? maxStrength : 1.0f;
  const float cell = std::min({grid.cellSize.x, grid.cellSize.y, grid.cellSize.z});
  gpu::FieldArrowPush push{};
  push.lengthPerForce = kStrongestArrowCells * cell / strongest;
  push.forceToColor = 1.0f / strongest;
  push.shaftWidthPixels = kShaftWidthPixels;
  return push;
}

} // namespace

FieldArrowRenderer::FieldArrowRenderer(const engine::Context& context, const HairRenderer& renderer,
                                       const compute::ForceFieldBuffers& field, float maxStrength)
    : mCellCount(field.cellCount), mPush(pushFor(field.gridDesc, maxStrength)),
      mPipeline(context, arrowDesc(renderer.samples())),
      mSet(context, mPipeline.setLayout(),
           std::initializer_list<engine::BoundBuffer>{{kArrowBindings[0], &renderer.cameraBuffer()},
                                                      {kArrowBindings[1], &field.grid},
                                                      {kArrowBindings[2], &field.forces}}) {}

float FieldArrowRenderer::maxStrength(std::span<const gpu::ForceSegmentGpu> segments) {
  float strongest = 0.0f;
  for (const gpu::ForceSegmentGpu& s : segments) strongest = std::max(strongest, std::abs(s.strength));
  return strongest;
}

void FieldArrowRenderer::record(VkCommandBuffer cmd) const {
  const VkDescriptorSet set = mSet.handle();
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, mPipeline.pipeline());
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, mPipeline.layout(), 0, 1, &set, 0, nullptr);
  vkCmdPushConstants(cmd, mPipeline.layout(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                     sizeof(mPush), &mPush);
  vkCmdDraw(cmd, gpu::kArrowVerticesPerCell, mCellCount, 0, 0);
}

} // namespace hs::app
