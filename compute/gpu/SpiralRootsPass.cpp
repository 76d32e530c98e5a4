#include "SpiralRootsPass.h"

#include "HairBuffers.h"
#include "spirv/spiral_roots_comp.h"

namespace hs::compute {

namespace {
constexpr VkDescriptorType kStorage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
constexpr VkDescriptorType kUniform = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
} // namespace

SpiralRootsPass::SpiralRootsPass(const engine::Context& context, const HairBuffers& b)
    : mPass(context, spiral_roots_comp_spv,
            std::initializer_list<engine::BoundBuffer>{
                {{gpu::kBindingPatch, kUniform}, &b.patch},
                {{gpu::kBindingWisps, kStorage}, &b.wisps},
                {{gpu::kBindingControlPoints, kStorage}, &b.controlPoints},
                {{gpu::kBindingStrands, kStorage}, &b.strands},
                {{gpu::kBindingStrandRoots, kStorage}, &b.roots},
                {{gpu::kBindingExplicitOffsets, kStorage}, &b.explicitOffsets},
            },
            sizeof(gpu::FormationPush)),
      mCount(b.strandCount) {}

void SpiralRootsPass::record(VkCommandBuffer cmd) const { mPass.dispatch(cmd, mCount, gpu::FormationPush{mCount, 0, 0, 0}); }

} // namespace hs::compute
