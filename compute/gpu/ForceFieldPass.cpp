// The GSFS field pass; see ForceFieldPass.h and shaders/force_field.comp.
#include "ForceFieldPass.h"

#include <algorithm>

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

// A group's time factor, as force_field.comp's timeFactor() takes it.
float timeFactor(const gpu::ForceGroupGpu& g, float time) {
  if (time < g.startTime) return 0.0f;
  if (g.duration > 0.0f) return std::max(0.0f, 1.0f - (time - g.startTime) / g.duration);
  return 1.0f;
}

std::vector<gpu::ForceGroupGpu> reachingGroups(const SparseForceField& field) {
  std::vector<bool> reaches(field.groups.size(), false);
  for (const gpu::ForceEntryGpu& e : field.entries) reaches[e.group] = true;
  std::vector<gpu::ForceGroupGpu> out;
  for (std::size_t g = 0; g < field.groups.size(); ++g)
    if (reaches[g]) out.push_back(field.groups[g]);
  return out;
}

} // namespace

ForceFieldPass::ForceFieldPass(const engine::Context& context, const gpu::GridGpu& grid,
                               std::span<const gpu::ForceSegmentGpu> segments, std::uint32_t falloffCells)
    : ForceFieldPass(sparseForceField(grid, segments, falloffCells), context, grid, falloffCells) {}

ForceFieldPass::ForceFieldPass(const SparseForceField& field, const engine::Context& context, const gpu::GridGpu& grid,
                               std::uint32_t falloffCells)
    : mFalloffCells(falloffCells), mBuffers(context, grid, field), mReachingGroups(reachingGroups(field)),
      mPass(context, force_field_comp_spv, fieldBuffers(mBuffers), sizeof(gpu::ForceFieldPush)) {}

bool ForceFieldPass::acts(float time) const {
  return std::any_of(mReachingGroups.begin(), mReachingGroups.end(),
                     [time](const gpu::ForceGroupGpu& g) { return timeFactor(g, time) > 0.0f; });
}

void ForceFieldPass::record(VkCommandBuffer cmd, float time) const {
  gpu::ForceFieldPush push{};
  push.time = time;
  push.cellCount = mBuffers.cellCount;
  mPass.dispatch(cmd, mBuffers.cellCount, push);
}

} // namespace hs::compute
