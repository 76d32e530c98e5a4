#include "WispFormation.h"

#include "Barriers.h"
#include "Context.h"

namespace hs::compute {

WispFormation::WispFormation(const engine::Context& context, const HairLayout& layout, const ScalpPatch& patch)
    : mContext(context), mBuffers(context, layout, patch), mSpiralRoots(context, mBuffers),
      mSkeletonFrames(context, mBuffers), mImitatorOffsets(context, mBuffers), mFuzziness(context, mBuffers),
      mSplineExpand(context, mBuffers), mTimer(context, kPassCount) {}

void WispFormation::record(VkCommandBuffer cmd, engine::GpuTimer* timer) const {
  auto mark = [&](const char* name) {
    if (timer) timer->mark(cmd, name);
  };
  mSpiralRoots.record(cmd);     // roots of every strand on the patch
  mark("spiral roots");
  engine::computeToCompute(cmd);
  mSkeletonFrames.record(cmd);  // frames along skeletons, from the skeleton roots' normals
  mark("skeleton frames");
  engine::computeToCompute(cmd);
  mImitatorOffsets.record(cmd); // strand control points from skeleton + carried offsets
  mark("imitator offsets");
  engine::computeToCompute(cmd);
  mFuzziness.record(cmd);       // perturbs the imitator control points in place
  mark("fuzziness");
  engine::computeToCompute(cmd);
  mSplineExpand.record(cmd);    // render points
  mark("spline expand");
}

std::vector<engine::PassTime> WispFormation::run() {
  mContext.submitAndWait([&](VkCommandBuffer cmd) {
    mTimer.begin(cmd);
    record(cmd, &mTimer);
  });
  return mTimer.passTimes();
}

} // namespace hs::compute
