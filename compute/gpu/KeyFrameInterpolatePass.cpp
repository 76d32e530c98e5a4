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

constexpr std::array<engine::BufferBinding, 5> kSlots{{
    {gpu::kBindingKeyPatch, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER},
    {gpu::kBindingKeyTransitions, kStorage},
    {gpu::kBindingKeyNodes, kStorage},
    {gpu::kBindingKeyControlPoints, kStorage},
    {gpu::kBindingKeyWisps, kStorage},
}};

const KeyFrameBuffers& checked(const KeyFrameBuffers& b, std::uint32_t tracks, std::uint32_t transitions,
                               std::uint32_t nodesPerKey) {
  const auto need = [](const engine::Buffer* buffer, const char* role, VkDeviceSize bytes) {
    if (!buffer) throw std::invalid_argument(std::string("key-frame interpolation: no ") + role + " buffer");
    if (buffer->size() < bytes)
      throw std::invalid_argument("key-frame interpolation: '" + buffer->name() + "' (" + role + ") holds " +
                                  std::to_string(buffer->size()) + " bytes, expected at least " +
                                  std::to_string(bytes));
  };
  need(b.patch, "scalp patch", sizeof(gpu::ScalpPatchGpu));
  need(b.transitions, "transitions", VkDeviceSize{transitions} * tracks * sizeof(gpu::KeyTransitionGpu));
  need(b.keyNodes, "key nodes", VkDeviceSize{transitions + 1} * nodesPerKey * sizeof(gpu::ControlPointGpu));
  need(b.controlPoints, "control points", VkDeviceSize{nodesPerKey} * sizeof(gpu::ControlPointGpu));
  need(b.wisps, "wisps", VkDeviceSize{tracks} * sizeof(gpu::WispGpu));
  return b;
}

} // namespace

KeyFrameInterpolatePass::KeyFrameInterpolatePass(const engine::Context& context, const KeyFrameBuffers& buffers,
                                                 std::uint32_t trackCount, std::uint32_t transitionCount,
                                                 std::uint32_t nodesPerKey, std::uint32_t firstTrack)
    : mTrackCount(trackCount),
      mTransitionCount(transitionCount),
      mNodesPerKey(nodesPerKey),
      mFirstTrack(firstTrack),
      mPass(context, keyframe_interpolate_comp_spv,
            std::initializer_list<engine::BoundBuffer>{
                {kSlots[0], checked(buffers, trackCount, transitionCount, nodesPerKey).patch},
                {kSlots[1], buffers.transitions},
                {kSlots[2], buffers.keyNodes},
                {kSlots[3], buffers.controlPoints},
                {kSlots[4], buffers.wisps},
            },
            sizeof(gpu::KeyFramePush)) {}

void KeyFrameInterpolatePass::record(VkCommandBuffer cmd, std::uint32_t transition, float t, float seconds) const {
  if (transition >= mTransitionCount)
    throw std::out_of_range("key-frame interpolation: transition " + std::to_string(transition) + " of " +
                            std::to_string(mTransitionCount));
  gpu::KeyFramePush push{};
  push.trackCount = mTrackCount;
  push.transition = transition;
  push.nodesPerKey = mNodesPerKey;
  push.t = t;
  push.seconds = seconds;
  push.firstTrack = mFirstTrack;
  mPass.dispatch(cmd, mTrackCount, push);
}

} // namespace hs::compute
