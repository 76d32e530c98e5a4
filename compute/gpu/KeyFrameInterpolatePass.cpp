// The key-frame interpolation pass; see KeyFrameInterpolatePass.h and
// shaders/keyframe_interpolate.comp.
#include "KeyFrameInterpolatePass.h"

#include <array>
#include <span>
#include <stdexcept>
#include <string>

#include "Buffer.h"
#include "HeadDistanceBuffers.h"
#include "KernelBindings.h"
#include "spirv/keyframe_hybrid_comp.h"
#include "spirv/keyframe_interpolate_comp.h"

namespace hs::compute {
namespace {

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
  if (b.masses || b.rest || b.rootFrames) {
    need(b.masses, "masses", VkDeviceSize{nodesPerKey} * sizeof(gpu::MassGpu));
    need(b.rest, "rest state", VkDeviceSize{nodesPerKey} * sizeof(gpu::MassRestGpu));
    need(b.rootFrames, "root frames", VkDeviceSize{tracks} * sizeof(gpu::FrameGpu));
  }
  return b;
}

// The kernel's buffers, from the list its GLSL declares them from (kernel_bindings.h).
std::vector<engine::BoundBuffer> boundBuffers(const KeyFrameBuffers& b, const HeadDistanceBuffers& head) {
  const engine::Buffer *scalp = b.patch, *transitions = b.transitions, *keyNodes = b.keyNodes,
                       *controlPoints = b.controlPoints, *wisps = b.wisps, *sdfGrid = &head.grid,
                       *sdfCells = &head.cells, *masses = b.masses, *rest = b.rest, *rootFrames = b.rootFrames;
  if (masses) return {HS_KEYFRAME_HYBRID_BUFFERS};
  return {HS_KEYFRAME_INTERPOLATE_BUFFERS};
}

} // namespace

KeyFrameInterpolatePass::KeyFrameInterpolatePass(const engine::Context& context, const KeyFrameBuffers& buffers,
                                                 std::uint32_t trackCount, std::uint32_t transitionCount,
                                                 std::uint32_t nodesPerKey, std::uint32_t firstTrack, float margin)
    : mTrackCount(trackCount),
      mTransitionCount(transitionCount),
      mNodesPerKey(nodesPerKey),
      mFirstTrack(firstTrack),
      mMargin(margin),
      mHybrid(buffers.masses != nullptr),
      mNoHead(buffers.head ? nullptr : std::make_unique<HeadDistanceBuffers>(context)),
      mPass(context, mHybrid ? std::span<const std::uint32_t>(keyframe_hybrid_comp_spv) : keyframe_interpolate_comp_spv,
            boundBuffers(checked(buffers, trackCount, transitionCount, nodesPerKey),
                         buffers.head ? *buffers.head : *mNoHead),
            sizeof(gpu::KeyFramePush), gpu::kWispWorkgroupSize) {}

KeyFrameInterpolatePass::~KeyFrameInterpolatePass() = default;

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
  push.margin = mMargin;
  push.collide = mNoHead ? 0u : 1u;
  mPass.dispatch(cmd, mTrackCount, push);
}

} // namespace hs::compute
