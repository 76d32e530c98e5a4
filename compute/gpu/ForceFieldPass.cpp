// The GSFS splat pass; see ForceFieldPass.h and shaders/force_field.comp.
#include "ForceFieldPass.h"

#include <stdexcept>
#include <string>

#include "ForceField.h"
#include "KernelBindings.h"
#include "Context.h"
#include "spirv/force_field_comp.h"
#include "spirv/force_splat_comp.h"

namespace hs::compute {
namespace {

// The kernel's buffers, from the list its GLSL declares them from (kernel_bindings.h).
std::vector<engine::BoundBuffer> splatBuffers(const ForceFieldBuffers& b) {
  const engine::Buffer *fieldGrid = &b.grid, *segments = &b.segments, *groups = &b.groups,
                       *groupForces = &b.groupForces;
  return {HS_FORCE_SPLAT_BUFFERS};
}

std::vector<engine::BoundBuffer> fieldBuffers(const ForceFieldBuffers& b) {
  const engine::Buffer *fieldGrid = &b.grid, *groups = &b.groups, *groupForces = &b.groupForces,
                       *fieldForces = &b.forces;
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
      mSplat(context, force_splat_comp_spv, splatBuffers(mBuffers), sizeof(gpu::ForceFieldPush)),
      mPass(context, force_field_comp_spv, fieldBuffers(mBuffers), sizeof(gpu::ForceFieldPush)) {
  if (mBuffers.groupCount == 0) return;
  gpu::ForceFieldPush push{};
  push.groupCount = mBuffers.groupCount;
  push.falloffCells = mFalloffCells;
  push.cellCount = mBuffers.cellCount;
  context.submitAndWait([&](VkCommandBuffer cmd) {
    mSplat.dispatch(cmd, mBuffers.cellCount * mBuffers.groupCount, push);
  });
}

void ForceFieldPass::record(VkCommandBuffer cmd, float time) const {
  gpu::ForceFieldPush push{};
  push.groupCount = mBuffers.groupCount;
  push.time = time;
  push.falloffCells = mFalloffCells;
  push.cellCount = mBuffers.cellCount;
  mPass.dispatch(cmd, mBuffers.cellCount, push);
}

} // namespace hs::compute
