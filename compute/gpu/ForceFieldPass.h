// The GSFS force field (§4.1.2). At construction each stroke group's segments are splatted on the
// host into its field at full strength, kept where it reaches (sparseForceField), and uploaded;
// every frame, record() weighs those fields by the groups' time factors into one force per cell
// (force_field.comp). Owns the
// field's buffers, its pipelines and descriptor sets; record() only records, so the caller (the
// simulation step) places the barrier before the dynamics kernel reads buffers().forces.
#pragma once

#include <cstdint>
#include <span>

#include <vulkan/vulkan.h>

#include "ComputePass.h"
#include "ForceFieldBuffers.h"
#include "hair_shared.h"

namespace hs::compute {

class ForceFieldPass {
public:
  // `segments`: every stroke's segments (liftForceStrokes), splatted and uploaded once. `falloffCells`: cells
  // around a crossed cell that also feel it, in [0, kMaxForceFalloffCells]; else
  // std::invalid_argument.
  ForceFieldPass(const engine::Context& context, const gpu::GridGpu& grid,
                 std::span<const gpu::ForceSegmentGpu> segments, std::uint32_t falloffCells);

  // The field at timeline `time` (seconds), one invocation per cell.
  void record(VkCommandBuffer cmd, float time) const;

  const ForceFieldBuffers& buffers() const { return mBuffers; }
  std::uint32_t falloffCells() const { return mFalloffCells; }

private:
  std::uint32_t mFalloffCells;
  ForceFieldBuffers mBuffers;
  ComputePass mPass;
};

} // namespace hs::compute
