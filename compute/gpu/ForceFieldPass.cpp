// The GSFS field pass; see ForceFieldPass.h and shaders/force_field.comp.
#include "ForceFieldPass.h"

#include "KernelBindings.h"
#include "spirv/force_field_comp.h"

namespace hs::compute {
namespace {

// The kernel's buffers, from the list its GLSL declares them from (kernel_bindings.h).
std::vector<engine::BoundBuffer> fieldBuffers(const ForceFieldBuffers& b) {
  const engine::Buffer *groups = &b.groups, *cellStarts = &b.cellStarts, *entries = &b.entries,
                       *fieldForces = &b.forces;
  return {HS_FORCE_FIELD_BUFFERS};
}

} // namespace

ForceFieldPass::ForceFieldPass(const engine::Context& context, const gpu::GridGpu& grid,
                               std::span<const gpu::ForceSegmentGpu> segments, std::uint32_t falloffCells)
    : mFalloffCells(falloffCells), mBuffers(context, grid, sparseForceField(grid, segments, falloffCells)),
      mPass(context, force_field_comp_spv, fieldBuffers(mBuffers), sizeof(gpu::ForceFieldPush)) {}

void ForceFieldPass::record(VkCommandBuffer cmd, float time) const {
  gpu::ForceFieldPush push{};
  push.time = time;
  push.cellCount = mBuffers.cellCount;
  mPass.dispatch(cmd, mBuffers.cellCount, push);
}

} // namespace hs::compute
