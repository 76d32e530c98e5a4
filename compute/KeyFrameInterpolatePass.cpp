// The key-frame interpolation pass; see KeyFrameInterpolatePass.h and
// shaders/keyframe_interpolate.comp.
#include "KeyFrameInterpolatePass.h"

#include <array>
#include <stdexcept>
#include <string>

#include "Buffer.h"
#include "keyframe_shared.h"
#include "spirv/keyframe_interpolate_comp.h"

namespace hs::compute {
namespace {

constexpr VkDescriptorType kStorage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;

constexpr std::array<engine::BufferBinding, 4> kSlots{{
    {gpu::kBindingKeyTransitions, kStorage},
    {gpu::kBindingKeyFrom, kStorage},
    {gpu::kBindingKeyTo, kStorage},
    {gpu::kBindingKeyOut, kStorage},
}};

std::uint32_t checkedCount(const engine::Buffer& transitions, std::uint32_t transitionCount,
                           const engine::Buffer& from, const engine::Buffer& to, const engine::Buffer& out) {
  const VkDeviceSize needed = VkDeviceSize{transitionCount} * sizeof(gpu::KeyTransitionGpu);
  if (transitions.size() < needed)
    throw std::invalid_argument("key-frame interpolation: '" + transitions.name() + "' holds " +
                                std::to_string(transitions.size()) + " bytes, expected at least " +
                                std::to_string(needed) + " for " + std::to_string(transitionCount) +
                                " transitions");
  if (from.size() != to.size() || out.size() != from.size())
    throw std::invalid_argument("key-frame interpolation: node buffers '" + from.name() + "' (" +
                                std::to_string(from.size()) + " bytes), '" + to.name() + "' (" +
                                std::to_string(to.size()) + "), '" + out.name() + "' (" +
                                std::to_string(out.size()) + ") must have the same size");
  return transitionCount;
}

} // namespace

KeyFrameInterpolatePass::KeyFrameInterpolatePass(const engine::Context& context, const engine::Buffer& transitions,
                                                 std::uint32_t transitionCount, const engine::Buffer& from,
                                                 const engine::Buffer& to, const engine::Buffer& out)
    : mTransitionCount(checkedCount(transitions, transitionCount, from, to, out)),
      mPass(context, keyframe_interpolate_comp_spv,
            std::initializer_list<engine::BoundBuffer>{
                {kSlots[0], &transitions},
                {kSlots[1], &from},
                {kSlots[2], &to},
                {kSlots[3], &out},
            },
            sizeof(gpu::KeyFramePush)) {}

void KeyFrameInterpolatePass::record(VkCommandBuffer cmd, float t, float seconds) const {
  gpu::KeyFramePush push{};
  push.transitionCount = mTransitionCount;
  push.t = t;
  push.seconds = seconds;
  mPass.dispatch(cmd, mTransitionCount, push);
}

} // namespace hs::compute
