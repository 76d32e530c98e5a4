// The physics–key-frame hybrid's per-frame rest state (keyframe_targets.comp): the key-frame path
// in the hair's skeleton control points becomes the root masses, shape targets, rest lengths and
// rest directions the dynamics pull toward. record() only records; the caller places barriers.
#pragma once

#include <vulkan/vulkan.h>

#include "ComputePass.h"

namespace hs::compute {

struct DynamicsBuffers;
struct HairBuffers;

class KeyFrameTargetsPass {
public:
  KeyFrameTargetsPass(const engine::Context& context, const HairBuffers& hair, const DynamicsBuffers& dynamics);
  void record(VkCommandBuffer cmd) const;

private:
  ComputePass mPass;
  std::uint32_t mWispCount;
};

} // namespace hs::compute
