// Wisp formation on the GPU (§3.5): from captured skeletons to every strand's render points, as a
// straight list of passes. This is the one place that orders the formation passes and places the
// barriers between them.
#pragma once

#include <vector>

#include <vulkan/vulkan.h>

#include "FuzzinessPass.h"
#include "GpuTimer.h"
#include "HairBuffers.h"
#include "ImitatorOffsetsPass.h"
#include "SkeletonFramesPass.h"
#include "SplineExpandPass.h"
#include "SpiralRootsPass.h"

namespace hs::compute {

class WispFormation {
public:
  static constexpr std::uint32_t kPassCount = 5;

  WispFormation(const engine::Context& context, const HairLayout& layout, const ScalpPatch& patch);

  // Records all passes; with a timer, a timestamp after each ("spiral roots", "skeleton frames",
  // "imitator offsets", "fuzziness", "spline expand"). Ends with the render points written.
  void record(VkCommandBuffer cmd, engine::GpuTimer* timer) const;
  // Records, submits and waits; returns the GPU time of each pass.
  std::vector<engine::PassTime> run();

  const HairBuffers& buffers() const { return mBuffers; }

private:
  const engine::Context& mContext;
  HairBuffers mBuffers;
  SpiralRootsPass mSpiralRoots;
  SkeletonFramesPass mSkeletonFrames;
  ImitatorOffsetsPass mImitatorOffsets;
  FuzzinessPass mFuzziness;
  SplineExpandPass mSplineExpand;
  engine::GpuTimer mTimer;
};

} // namespace hs::compute
