// The GSFS force field (§4.1.2). At construction each stroke group's segments are splatted on the
// host into its field at full strength, kept where it reaches (sparseForceField), and uploaded;
// every frame, record() weighs those fields by the groups' time factors into one force per cell
// (force_field.comp). Owns the
// field's buffers, its pipelines and descriptor sets; record() only records, so the caller (the
// simulation step) places the barrier before the dynamics kernel reads buffers().forces.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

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
  // Whether any stroke pushes at `time`: a group that reaches some cell with a time factor above 0
  // (the factor as force_field.comp takes it). While none does the field is zero everywhere, so a
  // frame records no field pass and the dynamics leave the field out (DynamicsPass::record).
  bool acts(float time) const;

  const ForceFieldBuffers& buffers() const { return mBuffers; }
  std::uint32_t falloffCells() const { return mFalloffCells; }

private:
  // From the field splatted once.
  ForceFieldPass(const SparseForceField& field, const engine::Context& context, const gpu::GridGpu& grid,
                 std::uint32_t falloffCells);

  std::uint32_t mFalloffCells;
  ForceFieldBuffers mBuffers;
  std::vector<gpu::ForceGroupGpu> mReachingGroups; // the groups with an entry in some cell
  ComputePass mPass;
};

} // namespace hs::compute
