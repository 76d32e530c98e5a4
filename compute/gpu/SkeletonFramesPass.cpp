#include "SkeletonFramesPass.h"

#include "HairBuffers.h"
#include "spirv/skeleton_frames_comp.h"

namespace hs::compute {

namespace {
constexpr VkDescriptorType kStorage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
constexpr VkDescriptorType kUniform = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
} // namespace

SkeletonFramesPass::SkeletonFramesPass(const engine::Context& context, const HairBuffers& b)
    : mPass(context, skeleton_frames_comp_spv,
            std::initializer_list<engine::BoundBuffer>{
                {{gpu::kBindingWisps, kStorage}, &b.wisps},
                {{gpu::kBindingControlPoints, kStorage}, &b.controlPoints},
                {{gpu::kBindingStrands, kStorage}, &b.strands},
                {{gpu::kBindingStrandRoots, kStorage}, &b.roots},
                {{gpu::kBindingFrames, kStorage}, &b.frames},
            },
            sizeof(gpu::FormationPush)),
      mCount(b.wispCount) {}

void SkeletonFramesPass::record(VkCommandBuffer cmd) const { mPass.dispatch(cmd, mCount, gpu::FormationPush{mCount, 0, 0, 0}); }

} // namespace hs::compute
