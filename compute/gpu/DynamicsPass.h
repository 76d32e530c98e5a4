// Mass-spring dynamics of every skeleton's physical masses, all sub-steps of a frame in one
// dispatch (dynamics.comp): gravity, the GSFS field, rest directions, lengths, head collision.
#pragma once

#include <vulkan/vulkan.h>

#include "ComputePass.h"

namespace hs::compute {

struct DynamicsBuffers;
struct ForceFieldBuffers;
struct HairBuffers;
struct HeadDistanceBuffers;

class DynamicsPass {
public:
  DynamicsPass(const engine::Context& context, const HairBuffers& hair, const DynamicsBuffers& dynamics,
               const HeadDistanceBuffers& head, const ForceFieldBuffers& field, std::uint32_t sweeps);
  void record(VkCommandBuffer cmd) const;

private:
  ComputePass mPass;
  std::uint32_t mWispCount;
  std::uint32_t mSweeps;
};

} // namespace hs::compute
