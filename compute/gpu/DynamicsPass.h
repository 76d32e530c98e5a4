// Mass-spring dynamics of every skeleton's physical masses, all sub-steps of a frame in one
// dispatch (dynamics.comp): gravity, the GSFS field, rest directions, lengths, head collision; then
// the skeleton control points rebuilt from the masses and their detail vectors, and (the hybrid) the
// skeleton frames along them.
#pragma once

#include <array>
#include <cstdint>

#include <vulkan/vulkan.h>

#include "ComputePass.h"

namespace hs::compute {

struct DynamicsBuffers;
struct ForceFieldBuffers;
struct HairBuffers;
struct HeadDistanceBuffers;

class DynamicsPass {
public:
  // `longestChain`: the most masses (control points) of any wisp it runs, in [1,
  // gpu::kMaxControlPoints]; the kernel is specialized for the smallest of 8, 16, 24, 32, 48 or 64 that
  // holds it (std::invalid_argument beyond). `skeletonFrames`: it also writes the skeleton frames
  // along the rebuilt control points (the hybrid, whose frame has no skeleton-frames pass).
  DynamicsPass(const engine::Context& context, const HairBuffers& hair, const DynamicsBuffers& dynamics,
               const HeadDistanceBuffers& head, const ForceFieldBuffers& field, std::uint32_t sweeps,
               std::uint32_t longestChain, bool skeletonFrames = false);
  // `field`: whether the GSFS field acts this frame (ForceFieldPass::acts); without it the masses
  // feel none and the field's buffer is not read.
  void record(VkCommandBuffer cmd, bool field = true) const;
  // The chain length the kernel was specialized for.
  std::uint32_t chainMasses() const { return mConstants[0]; }
  bool writesSkeletonFrames() const { return mConstants[1] != 0; }

  // The specialization for chains of up to `longestChain` masses (8, 16, 24, 32, 48 or 64).
  static std::uint32_t chainVariant(std::uint32_t longestChain);

private:
  std::array<std::uint32_t, 2> mConstants; // before mPass: the chain length and the frames, it is specialized with them
  ComputePass mPass;
  std::uint32_t mWispCount;
  std::uint32_t mSweeps;
};

} // namespace hs::compute
