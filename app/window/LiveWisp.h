// The wisp growing under the pen. While a stroke is being drawn the app captures it as far as it
// goes (the same StrokeCapture as a finished stroke, so pressure fans it out and tilt frays it
// exactly as it will be kept) and hands the captured wisp to update(); record() forms it on the GPU
// with the formation passes of any hairstyle and the renderer draws it over the hair.
//
// Pipelines and buffers are made once per strand count, with room for the longest skeleton a stroke
// can give (kMaxControlPoints): an update only packs the one-wisp layout on the host (a few
// kilobytes) into a staging buffer, and the next record() copies it into the device buffers before
// the passes. Host writes: one frame in flight.
#pragma once

#include <cstdint>

#include <vulkan/vulkan.h>

#include "Buffer.h"
#include "HairLayout.h"
#include "HeadDistanceBuffers.h"
#include "WispFormation.h"

namespace hs::compute {
class HeadDistanceField;
class ScalpPatch;
} // namespace hs::compute

namespace hs::app {

class LiveWisp {
public:
  // Buffers for `style.strandCount` strands, formed like the scene's hair: `settings` and the
  // render points pushed `collisionMargin` out of `head` (uploaded here; the field need not outlive
  // this). `first` is in the buffers from the start.
  LiveWisp(const engine::Context& context, const compute::ScalpPatch& patch, const compute::HeadDistanceField& head,
           float collisionMargin, const compute::FormationSettings& settings, const compute::CapturedWisp& first,
           const compute::WispStyle& style);

  std::uint32_t strandCount() const { return mStrandCount; }
  // Stages `wisp` for the next record(). Throws std::invalid_argument when style.strandCount is not
  // this one's (make another LiveWisp), compute::LayoutError for a wisp no layout takes.
  void update(const compute::CapturedWisp& wisp, const compute::WispStyle& style);
  // Copies what update() staged, if anything, then forms the wisp; ends with its render points
  // written (order the draw after it with a compute-to-render barrier (engine::computeToRender)). With a timer, one
  // timestamp after it all ("live wisp").
  void record(VkCommandBuffer cmd, engine::GpuTimer* timer);

  const compute::HairBuffers& buffers() const { return mFormation.buffers(); }
  // The layout of the last update: what the buffers hold once the next record() has run.
  const compute::HairLayout& layout() const { return mLayout; }

private:
  void stage();

  const engine::Context& mContext;
  compute::FormationSettings mSettings;
  std::uint32_t mStrandCount;
  compute::HairLayout mLayout;
  compute::HeadDistanceBuffers mHead;
  compute::WispFormation mFormation;
  engine::Buffer mStaging; // WispGpu, then room for kMaxControlPoints ControlPointGpu, then StrandGpu[]
  bool mStaged = false;
};

} // namespace hs::app
