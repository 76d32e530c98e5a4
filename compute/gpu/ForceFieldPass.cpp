// The GSFS splat pass; see ForceFieldPass.h and shaders/force_field.comp.
#include "ForceFieldPass.h"

#include <array>
#include <stdexcept>
#include <string>

#include "ForceField.h"
#include "spirv/force_field_comp.h"

namespace hs::compute {
namespace {

constexpr VkDescriptorType kStorage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
constexpr VkDescriptorType kUniform = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;

constexpr std::array<engine::BufferBinding, 3> kSlots{{
    {gpu::kBindingFieldGrid, kUniform},
    {gpu::kBindingFieldSegments, kStorage},
    {gpu::kBindingFieldForces, kStorage},
}};

std::uint32_t checkedFalloff(std::uint32_t falloffCells) {
  if (falloffCells > kMaxForceFalloffCells)
    throw std::invalid_argument("force field falloff: expected an integer in [0, " +
                                std::to_string(kMaxForceFalloffCells) + "] cells, got " +
                                std::to_string(falloffCells));
  return falloffCells;
}

} // namespace

ForceFieldPass::ForceFieldPass(const engine::Context& context, const gpu::GridGpu& grid,
                               std::span<const gpu::ForceSegmentGpu> segments, std::uint32_t falloffCells)
    : mFalloffCells(checkedFalloff(falloffCells)), mBuffers(context, grid, segments),
      mPass(context, force_field_comp_spv,
            std::initializer_list<engine::BoundBuffer>{
                {kSlots[0], &mBuffers.grid},
                {kSlots[1], &mBuffers.segments},
                {kSlots[2], &mBuffers.forces},
            },
            sizeof(gpu::ForceFieldPush)) {}

void ForceFieldPass::record(VkCommandBuffer cmd, float time) const {
  gpu::ForceFieldPush push{};
  push.segmentCount = mBuffers.segmentCount;
  push.time = time;
  push.falloffCells = mFalloffCells;
  mPass.dispatch(cmd, mBuffers.cellCount, push);
}

} // namespace hs::compute
