#include "HeadCollisionPass.h"

#include <atomic>
#include <cmath>
#include <stdexcept>
#include <string>

#include "Buffer.h"
#include "HairBuffers.h"
#include "HeadDistanceBuffers.h"
#include "KernelBindings.h"
#include "spirv/head_collision_comp.h"

namespace hs::compute {

namespace {
std::atomic<CollisionMethod> gMethod{CollisionMethod::Sample};

// The kernel's buffers, from the list its GLSL declares them from (kernel_bindings.h).
std::vector<engine::BoundBuffer> boundBuffers(const engine::Buffer* strands, const engine::Buffer* points,
                                              const HeadDistanceBuffers& head) {
  const engine::Buffer *sdfGrid = &head.grid, *sdfCells = &head.cells;
  return {HS_HEAD_COLLISION_BUFFERS};
}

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
    : mPass(context, head_collision_comp_spv, boundBuffers(&strands, &renderPoints, head), sizeof(gpu::CollisionPush)),
      mCount(strandCount), mMargin(checkedMargin(margin)) {}

HeadCollisionPass::HeadCollisionPass(const engine::Context& context, const HairBuffers& hair,
                                     const HeadDistanceBuffers& head, float margin)
    : HeadCollisionPass(context, hair.strands, hair.renderPoints, hair.strandCount, head, margin) {}

void HeadCollisionPass::setMethod(CollisionMethod method) { gMethod.store(method); }
CollisionMethod HeadCollisionPass::method() { return gMethod.load(); }

void HeadCollisionPass::record(VkCommandBuffer cmd) const {
  mPass.dispatch(cmd, mCount, gpu::CollisionPush{mCount, mMargin, static_cast<std::uint32_t>(method()), 0u});
}

} // namespace hs::compute
