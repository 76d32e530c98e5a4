#include "KeyFrameTargetsPass.h"

#include "DynamicsBuffers.h"
#include "HairBuffers.h"
#include "keyframe_shared.h"
#include "spirv/keyframe_targets_comp.h"

namespace hs::compute {
namespace {

constexpr VkDescriptorType kStorage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;

const engine::BufferBinding kTargetBindings[] = {
    {gpu::kBindingTargetWisps, kStorage}, {gpu::kBindingTargetControlPoints, kStorage},
    {gpu::kBindingTargetMasses, kStorage}, {gpu::kBindingTargetRest, kStorage},
    {gpu::kBindingTargetRootFrames, kStorage}};

} // namespace

KeyFrameTargetsPass::KeyFrameTargetsPass(const engine::Context& context, const HairBuffers& hair,
                                         const DynamicsBuffers& d)
    : mPass(context, keyframe_targets_comp_spv,
            std::initializer_list<engine::BoundBuffer>{{kTargetBindings[0], &hair.wisps},
                                                       {kTargetBindings[1], &hair.controlPoints},
                                                       {kTargetBindings[2], &d.masses},
                                                       {kTargetBindings[3], &d.rest},
                                                       {kTargetBindings[4], &d.rootFrames}},
            sizeof(gpu::KeyTargetsPush)),
      mWispCount(hair.wispCount) {}

void KeyFrameTargetsPass::record(VkCommandBuffer cmd) const {
  gpu::KeyTargetsPush push{};
  push.trackCount = mWispCount;
  mPass.dispatch(cmd, mWispCount, push);
}

} // namespace hs::compute
