// Key-frame in-betweens on the GPU (keyframe_interpolate.comp, §4.2.3-4.2.4): one invocation per
// track moves its nodes from key A toward key B with per-axis slow-in/slow-out and the drag noise,
// writing the hair's skeleton control points and every wisp's root (u,v); in the hybrid
// (keyframe_hybrid.comp) also the rest state the dynamics pull toward. The buffers belong to
// the caller (KeyFramePlayer); the pass owns its pipeline and descriptor set over them, and
// record() only records, so the caller places every barrier.
#pragma once

#include <cstdint>
#include <memory>

#include <vulkan/vulkan.h>

#include "ComputePass.h"

namespace hs::engine {
class Buffer;
}

namespace hs::compute {

struct HeadDistanceBuffers;

struct KeyFrameBuffers {
  const engine::Buffer* patch = nullptr;         // uniform ScalpPatchGpu
  const engine::Buffer* transitions = nullptr;   // KeyTransitionGpu[transitionCount * trackCount]
  const engine::Buffer* keyNodes = nullptr;      // ControlPointGpu[(transitionCount + 1) * nodesPerKey]
  const engine::Buffer* controlPoints = nullptr; // ControlPointGpu[>= nodesPerKey], written
  const engine::Buffer* wisps = nullptr;         // WispGpu[>= trackCount], rootUV written
  const HeadDistanceBuffers* head = nullptr;     // nodes kept out of it; none: no collision
  // The hybrid (keyframe_hybrid.comp), when all three are given: the path is also written as the
  // masses' rest state (root masses on the path, targets, rest lengths and directions).
  const engine::Buffer* masses = nullptr;        // MassGpu[>= nodesPerKey], root masses written
  const engine::Buffer* rest = nullptr;          // MassRestGpu[>= nodesPerKey], written
  const engine::Buffer* rootFrames = nullptr;    // FrameGpu[>= trackCount]
};

class KeyFrameInterpolatePass {
public:
  // Every buffer must outlive the pass. Throws std::invalid_argument naming the buffer if one is
  // missing or smaller than the counts need. `firstTrack`: the index of track 0 in the whole
  // hairstyle when these tracks are a batch of it (the drag noise follows each track's own index).
  // With buffers.head, every node after a root ends at least `margin` outside the head, or as far
  // out as its two keys blended, where that is less (so keys play back exactly).
  KeyFrameInterpolatePass(const engine::Context& context, const KeyFrameBuffers& buffers, std::uint32_t trackCount,
                          std::uint32_t transitionCount, std::uint32_t nodesPerKey, std::uint32_t firstTrack = 0,
                          float margin = 0.0f);
  ~KeyFrameInterpolatePass();

  // The in-between at fraction t of transition `transition` (0 = its key A, 1 = key B);
  // `seconds` is the timeline time the drag noise is evaluated at. Throws std::out_of_range for a
  // transition past the last.
  void record(VkCommandBuffer cmd, std::uint32_t transition, float t, float seconds) const;

  std::uint32_t trackCount() const { return mTrackCount; }
  std::uint32_t transitionCount() const { return mTransitionCount; }
  // Writes the hybrid's rest state too (KeyFrameBuffers::masses, rest, rootFrames given).
  bool hybrid() const { return mHybrid; }

private:
  std::uint32_t mTrackCount;
  std::uint32_t mTransitionCount;
  std::uint32_t mNodesPerKey;
  std::uint32_t mFirstTrack;
  float mMargin;
  bool mHybrid;
  std::unique_ptr<HeadDistanceBuffers> mNoHead; // before mPass: bound by it when there is no head
  ComputePass mPass;
};

} // namespace hs::compute
