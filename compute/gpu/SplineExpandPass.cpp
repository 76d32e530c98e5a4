#include "SplineExpandPass.h"

#include "HairBuffers.h"
#include "spirv/spline_expand_comp.h"

namespace hs::compute {

namespace {
constexpr VkDescriptorType kStorage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
constexpr VkDescriptorType kUniform = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
} // namespace

SplineExpandPass::SplineExpandPass(const engine::Context& context, const HairBuffers& b)
    : mPass(context, spline_expand_comp_spv,
            std::initializer_list<engine::BoundBuffer>{
                {{gpu::kBindingWisps, kStorage}, &b.wisps},
                {{gpu::kBindingControlPoints, kStorage}, &b.controlPoints},
                {{gpu::kBindingStrands, kStorage}, &b.strands},
                {{gpu::kBindingStrandRoots, kStorage}, &b.roots},
                {{gpu::kBindingStrandPoints, kStorage}, &b.strandPoints},
                {{gpu::kBindingRenderPoints, kStorage}, &b.renderPoints},
            },
            sizeof(gpu::FormationPush)),
      mCount(b.strandCount) {}

void SplineExpandPass::record(VkCommandBuffer cmd) const { mPass.dispatch(cmd, mCount, gpu::FormationPush{mCount, 0, 0, 0}); }

} // namespace hs::compute
