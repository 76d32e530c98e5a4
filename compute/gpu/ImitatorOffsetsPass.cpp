#include "ImitatorOffsetsPass.h"

#include "HairBuffers.h"
#include "spirv/imitator_offsets_comp.h"

namespace hs::compute {

namespace {
constexpr VkDescriptorType kStorage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
constexpr VkDescriptorType kUniform = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
} // namespace

ImitatorOffsetsPass::ImitatorOffsetsPass(const engine::Context& context, const HairBuffers& b)
    : mPass(context, imitator_offsets_comp_spv,
            std::initializer_list<engine::BoundBuffer>{
                {{gpu::kBindingWisps, kStorage}, &b.wisps},
                {{gpu::kBindingControlPoints, kStorage}, &b.controlPoints},
                {{gpu::kBindingStrands, kStorage}, &b.strands},
                {{gpu::kBindingStrandRoots, kStorage}, &b.roots},
                {{gpu::kBindingExplicitOffsets, kStorage}, &b.explicitOffsets},
                {{gpu::kBindingFrames, kStorage}, &b.frames},
                {{gpu::kBindingStrandPoints, kStorage}, &b.strandPoints},
            },
            sizeof(gpu::FormationPush)),
      mCount(b.strandCount) {}

void ImitatorOffsetsPass::record(VkCommandBuffer cmd) const { mPass.dispatch(cmd, mCount, gpu::FormationPush{mCount, 0, 0, 0}); }

} // namespace hs::compute
