// Key-frame in-betweens on the GPU (keyframe_interpolate.comp, §4.2.3-4.2.4): one invocation per
// matched wisp moves its nodes from key A toward key B with per-axis slow-in/slow-out and the drag
// noise. The buffers belong to the caller (the timeline); the pass owns its pipeline and
// descriptor set over them, and record() only records, so the caller places every barrier.
#pragma once

#include <cstdint>

#include <vulkan/vulkan.h>

#include "ComputePass.h"

namespace hs::engine {
class Buffer;
}

namespace hs::compute {

class KeyFrameInterpolatePass {
public:
  // `transitions`: transitionCount gpu::KeyTransitionGpu; `from`/`to`: vec4 nodes at key A and B
  // (w = along at A); `out`: vec4 nodes written by record(). Every buffer must outlive the pass.
  // Throws std::invalid_argument if `transitions` holds fewer than transitionCount entries or the
  // node buffers differ in size.
  KeyFrameInterpolatePass(const engine::Context& context, const engine::Buffer& transitions,
                          std::uint32_t transitionCount, const engine::Buffer& from, const engine::Buffer& to,
                          const engine::Buffer& out);

  // The in-between at fraction t of the transition (0 = key A, 1 = key B); `seconds` is the
  // timeline time the drag noise is evaluated at.
  void record(VkCommandBuffer cmd, float t, float seconds) const;

  std::uint32_t transitionCount() const { return mTransitionCount; }

private:
  std::uint32_t mTransitionCount;
  ComputePass mPass;
};

} // namespace hs::compute
