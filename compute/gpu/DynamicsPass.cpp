#include "DynamicsPass.h"

#include <stdexcept>
#include <string>

#include "DynamicsBuffers.h"
#include "ForceFieldBuffers.h"
#include "HairBuffers.h"
#include "HeadDistanceBuffers.h"
#include "KernelBindings.h"
#include "spirv/dynamics_comp.h"

namespace hs::compute {

namespace {

// The kernel's buffers, from the list its GLSL declares them from (kernel_bindings.h).
std::vector<engine::BoundBuffer> boundBuffers(const HairBuffers& hair, const DynamicsBuffers& d,
                                              const HeadDistanceBuffers& head, const ForceFieldBuffers& field) {
  const engine::Buffer *wisps = &hair.wisps, *masses = &d.masses, *massTexels = &d.masses, *rest = &d.rest,
                       *rootFrames = &d.rootFrames,
                       *params = &d.params, *sdfGrid = &head.grid, *sdfCells = &head.cells,
                       *fieldGrid = &field.grid, *fieldForces = &field.forces, *controlPoints = &hair.controlPoints,
                       *scalp = &hair.patch, *frames = &hair.frames;
  return {HS_DYNAMICS_BUFFERS};
}

} // namespace

std::uint32_t DynamicsPass::chainVariant(std::uint32_t longestChain) {
  for (std::uint32_t size : {8u, 16u, 24u, 32u, 48u, 64u})
    if (longestChain <= size && size <= gpu::kMaxControlPoints) return size;
  throw std::invalid_argument("dynamics: a chain of " + std::to_string(longestChain) + " masses is longer than " +
                              std::to_string(gpu::kMaxControlPoints));
}

DynamicsPass::DynamicsPass(const engine::Context& context, const HairBuffers& hair, const DynamicsBuffers& d,
                           const HeadDistanceBuffers& head, const ForceFieldBuffers& field, std::uint32_t sweeps,
                           std::uint32_t longestChain, bool skeletonFrames)
    : mConstants{chainVariant(longestChain), skeletonFrames ? 1u : 0u},
      mPass(context, dynamics_comp_spv, boundBuffers(hair, d, head, field), sizeof(gpu::DynamicsPush),
            gpu::kWispWorkgroupSize, mConstants),
      mWispCount(hair.wispCount), mSweeps(sweeps) {}

void DynamicsPass::record(VkCommandBuffer cmd, bool field) const {
  mPass.dispatch(cmd, mWispCount, gpu::DynamicsPush{mSweeps, field ? 1u : 0u, 0, 0});
}

} // namespace hs::compute
