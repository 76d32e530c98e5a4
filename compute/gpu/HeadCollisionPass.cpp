#include "HeadCollisionPass.h"

#include <cmath>
#include <initializer_list>
#include <stdexcept>
#include <string>

#include "Buffer.h"
#include "HairBuffers.h"
#include "HeadDistanceBuffers.h"
#include "hair_shared.h"
#include "spirv/head_collision_comp.h"

namespace hs::compute {

namespace {
constexpr VkDescriptorType kStorage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
constexpr VkDescriptorType kUniform = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;

constexpr engine::BufferBinding kSlots[] = {
    {gpu::kBindingCollisionStrands, kStorage},
    {gpu::kBindingCollisionPoints, kStorage},
    {gpu::kBindingCollisionSdfGrid, kUniform},
    {gpu::kBindingCollisionSdfValues, kStorage},
};

float checkedMargin(float margin) {
  if (!std::isfinite(margin) || margin < 0.0f) {
    throw std::invalid_argument("head collision: margin " + std::to_string(margin) +
                                " must be finite and >= 0 (scene units)");
  }
  return margin;
}
} // namespace

HeadCollisionPass::HeadCollisionPass(const engine::Context& context, const engine::Buffer& strands,
                                     const engine::Buffer& renderPoints, std::uint32_t strandCount,
                                     const HeadDistanceBuffers& head, float margin)
    : mPass(context, head_collision_comp_spv,
            std::initializer_list<engine::BoundBuffer>{
                {kSlots[0], &strands},
                {kSlots[1], &renderPoints},
                {kSlots[2], &head.grid},
                {kSlots[3], &head.values},
            },
            sizeof(gpu::CollisionPush)),
      mCount(strandCount), mMargin(checkedMargin(margin)) {}

HeadCollisionPass::HeadCollisionPass(const engine::Context& context, const HairBuffers& hair,
                                     const HeadDistanceBuffers& head, float margin)
    : HeadCollisionPass(context, hair.strands, hair.renderPoints, hair.strandCount, head, margin) {}


void HeadCollisionPass::record(VkCommandBuffer cmd) const {
  mPass.dispatch(cmd, mCount, gpu::CollisionPush{mCount, mMargin, 0u, 0u});
}

} // namespace hs::compute
