#include "WispFormation.h"

#include "Barriers.h"
#include "Context.h"

namespace hs::compute {

WispFormation::WispFormation(const engine::Context& context, const HairLayout& layout, const ScalpPatch& patch,
                             const HeadDistanceBuffers* head, float collisionMargin, const HairCapacity& capacity)
    : mContext(context), mBuffers(context, layout, patch, capacity), mSpiralRoots(context, mBuffers),
      mSkeletonFrames(context, mBuffers), mImitatorOffsets(context, mBuffers), mFuzziness(context, mBuffers),
      mSplineExpand(context, mBuffers), mTimer(context, kPassCount) {
  if (head) mCollision.emplace(context, mBuffers, *head, collisionMargin);
}

void WispFormation::record(VkCommandBuffer cmd, engine::GpuTimer* timer) const {
  recordRoots(cmd, timer);
  engine::computeToCompute(cmd);
  recordFollowers(cmd, timer);
}

void WispFormation::recordRoots(VkCommandBuffer cmd, engine::GpuTimer* timer) const {
  mSpiralRoots.record(cmd); // roots of every strand on the patch
  if (timer) timer->mark(cmd, "spiral roots");
}

void WispFormation::recordFollowers(VkCommandBuffer cmd, engine::GpuTimer* timer) const {
  auto mark = [&](const char* name) {
    if (timer) timer->mark(cmd, name);
  };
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
  if (mCollision) {
    engine::computeToCompute(cmd);
    mCollision->record(cmd);    // render points out of the head
    mark("head collision");
  }
}

std::vector<engine::PassTime> WispFormation::run() {
  mContext.submitAndWait([&](VkCommandBuffer cmd) {
    mTimer.begin(cmd);
    record(cmd, &mTimer);
  });
  return mTimer.passTimes();
}

} // namespace hs::compute
