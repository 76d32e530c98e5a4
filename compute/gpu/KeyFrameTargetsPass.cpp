#include "KeyFrameTargetsPass.h"

#include "DynamicsBuffers.h"
#include "HairBuffers.h"
#include "KernelBindings.h"
#include "spirv/keyframe_targets_comp.h"

namespace hs::compute {
namespace {

// The kernel's buffers, from the list its GLSL declares them from (kernel_bindings.h).
std::vector<engine::BoundBuffer> boundBuffers(const HairBuffers& hair, const DynamicsBuffers& d) {
  const engine::Buffer *wisps = &hair.wisps, *controlPoints = &hair.controlPoints, *masses = &d.masses,
                       *rest = &d.rest, *rootFrames = &d.rootFrames;
  return {HS_KEYFRAME_TARGETS_BUFFERS};
}

} // namespace

KeyFrameTargetsPass::KeyFrameTargetsPass(const engine::Context& context, const HairBuffers& hair,
                                         const DynamicsBuffers& d)
    : mPass(context, keyframe_targets_comp_spv, boundBuffers(hair, d), sizeof(gpu::KeyTargetsPush),
            gpu::kWispWorkgroupSize),
      mWispCount(hair.wispCount) {}

void KeyFrameTargetsPass::record(VkCommandBuffer cmd) const {
  gpu::KeyTargetsPush push{};
  push.trackCount = mWispCount;
  mPass.dispatch(cmd, mWispCount, push);
}

} // namespace hs::compute
