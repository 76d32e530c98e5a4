#include "DynamicsPass.h"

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
  const engine::Buffer *wisps = &hair.wisps, *masses = &d.masses, *rest = &d.rest, *rootFrames = &d.rootFrames,
                       *params = &d.params, *sdfGrid = &head.grid, *sdfValues = &head.values,
                       *fieldGrid = &field.grid, *fieldForces = &field.forces;
  return {HS_DYNAMICS_BUFFERS};
}

} // namespace

DynamicsPass::DynamicsPass(const engine::Context& context, const HairBuffers& hair, const DynamicsBuffers& d,
                           const HeadDistanceBuffers& head, const ForceFieldBuffers& field, std::uint32_t sweeps)
    : mPass(context, dynamics_comp_spv, boundBuffers(hair, d, head, field), sizeof(gpu::DynamicsPush),
            gpu::kWispWorkgroupSize),
      mWispCount(hair.wispCount), mSweeps(sweeps) {}

void DynamicsPass::record(VkCommandBuffer cmd) const { mPass.dispatch(cmd, mWispCount, gpu::DynamicsPush{mSweeps, 0, 0, 0}); }

} // namespace hs::compute
