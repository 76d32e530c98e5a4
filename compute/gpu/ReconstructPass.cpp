#include "ReconstructPass.h"

#include "DynamicsBuffers.h"
#include "HairBuffers.h"
#include "KernelBindings.h"
#include "spirv/reconstruct_comp.h"

namespace hs::compute {

namespace {

// The kernel's buffers, from the list its GLSL declares them from (kernel_bindings.h).
std::vector<engine::BoundBuffer> boundBuffers(const HairBuffers& hair, const DynamicsBuffers& d) {
  const engine::Buffer *wisps = &hair.wisps, *masses = &d.masses, *rest = &d.rest, *rootFrames = &d.rootFrames,
                       *params = &d.params, *controlPoints = &hair.controlPoints;
  return {HS_RECONSTRUCT_BUFFERS};
}

} // namespace

ReconstructPass::ReconstructPass(const engine::Context& context, const HairBuffers& hair, const DynamicsBuffers& d)
    : mPass(context, reconstruct_comp_spv, boundBuffers(hair, d), 0, gpu::kWispWorkgroupSize),
      mWispCount(hair.wispCount) {}

void ReconstructPass::record(VkCommandBuffer cmd) const { mPass.dispatch(cmd, mWispCount); }

} // namespace hs::compute
