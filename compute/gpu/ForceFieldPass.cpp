// The GSFS splat pass; see ForceFieldPass.h and shaders/force_field.comp.
#include "ForceFieldPass.h"

#include <stdexcept>
#include <string>

#include "ForceField.h"
#include "KernelBindings.h"
#include "spirv/force_field_comp.h"

namespace hs::compute {
namespace {

// The kernel's buffers, from the list its GLSL declares them from (kernel_bindings.h).
std::vector<engine::BoundBuffer> boundBuffers(const ForceFieldBuffers& b) {
  const engine::Buffer *fieldGrid = &b.grid, *segments = &b.segments, *fieldForces = &b.forces;
  return {HS_FORCE_FIELD_BUFFERS};
}

std::uint32_t checkedFalloff(std::uint32_t falloffCells) {
  if (falloffCells > kMaxForceFalloffCells)
    throw std::invalid_argument("force field falloff: expected an integer in [0, " +
                                std::to_string(kMaxForceFalloffCells) + "] cells, got " +
                                std::to_string(falloffCells));
  return falloffCells;
}

} // namespace

ForceFieldPass::ForceFieldPass(const engine::Context& context, const gpu::GridGpu& grid,
                               std::span<const gpu::ForceSegmentGpu> segments, std::uint32_t falloffCells)
    : mFalloffCells(checkedFalloff(falloffCells)), mBuffers(context, grid, segments),
      mPass(context, force_field_comp_spv, boundBuffers(mBuffers), sizeof(gpu::ForceFieldPush)) {}

void ForceFieldPass::record(VkCommandBuffer cmd, float time) const {
  gpu::ForceFieldPush push{};
  push.segmentCount = mBuffers.segmentCount;
  push.time = time;
  push.falloffCells = mFalloffCells;
  mPass.dispatch(cmd, mBuffers.cellCount, push);
}

} // namespace hs::compute
