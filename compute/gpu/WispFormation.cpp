#include "WispFormation.h"

#include <atomic>

#include "Barriers.h"
#include "Context.h"
#include "Passes.h"

namespace hs::compute {

namespace {
std::atomic<FormationMethod> gMethod{FormationMethod::Fused};
} // namespace

void WispFormation::setMethod(FormationMethod method) { gMethod.store(method); }
FormationMethod WispFormation::method() { return gMethod.load(); }

WispFormation::WispFormation(const engine::Context& context, const HairLayout& layout, const ScalpPatch& patch,
                             const HeadDistanceBuffers* head, float collisionMargin, const HairCapacity& capacity)
    : mContext(context), mBuffers(context, layout, patch, capacity),
      mSpiralRoots(context, mBuffers, Pass::SpiralRoots), mSkeletonFrames(context, mBuffers, Pass::SkeletonFrames),
      mImitatorOffsets(context, mBuffers, Pass::ImitatorOffsets),
      mFuzziness(context, mBuffers, Pass::Fuzziness, head, collisionMargin),
      mSplineExpand(context, mBuffers, Pass::SplineExpand),
      mTimer(context, static_cast<std::uint32_t>(kPasses.size())) {
  if (method() == FormationMethod::Fused) {
    mFused = std::make_unique<StrandFormationPass>(context, mBuffers, head, collisionMargin);
  } else if (head && HeadCollisionPass::method() != CollisionMethod::Control) {
    mCollision.emplace(context, mBuffers, *head, collisionMargin);
  }
}

void WispFormation::record(VkCommandBuffer cmd, engine::GpuTimer* timer) const {
  recordFrames(cmd, timer);
  recordStrands(cmd, timer, true);
}

void WispFormation::recordFrames(VkCommandBuffer cmd, engine::GpuTimer* timer) const {
  mSkeletonFrames.record(cmd); // frames along skeletons, from the scalp normals under their roots
  if (timer) timer->mark(cmd, std::string(passName(Pass::SkeletonFrames)));
  engine::computeToCompute(cmd);
}

void WispFormation::recordStrands(VkCommandBuffer cmd, engine::GpuTimer* timer, bool placeRoots) const {
  auto mark = [&](Pass pass) {
    if (timer) timer->mark(cmd, std::string(passName(pass)));
  };
  if (mFused) {
    // Roots, strand points and render points, out of the head.
    mFused->record(cmd, placeRoots, mFormedStrands, mLengths);
    mark(Pass::StrandFormation);
    return;
  }
  if (placeRoots) {
    mSpiralRoots.record(cmd); // roots of every strand on the patch
    mark(Pass::SpiralRoots);
    engine::computeToCompute(cmd);
  }
  mImitatorOffsets.record(cmd); // strand control points from skeleton + carried offsets
  mark(Pass::ImitatorOffsets);
  engine::computeToCompute(cmd);
  mFuzziness.record(cmd, mLengths); // perturbs the imitator control points in place, then their lengths
  mark(Pass::Fuzziness);
  engine::computeToCompute(cmd);
  mSplineExpand.record(cmd);    // render points
  mark(Pass::SplineExpand);
  if (mCollision) {
    engine::computeToCompute(cmd);
    mCollision->record(cmd);    // render points out of the head
    mark(Pass::HeadCollision);
  }
}

void WispFormation::appendPasses(std::vector<Pass>& passes, bool frames, bool placeRoots) const {
  if (frames) passes.push_back(Pass::SkeletonFrames);
  if (mFused) {
    passes.push_back(Pass::StrandFormation);
    return;
  }
  if (placeRoots) passes.push_back(Pass::SpiralRoots);
  passes.insert(passes.end(), {Pass::ImitatorOffsets, Pass::Fuzziness, Pass::SplineExpand});
  if (mCollision) passes.push_back(Pass::HeadCollision);
}

void WispFormation::keepRestLengths() {
  const std::uint32_t formed = mFormedStrands;
  mFormedStrands = UINT32_MAX; // every strand's rest lengths, whatever level is drawn
  mLengths = gpu::kLengthsRecord;
  mContext.submitAndWait([&](VkCommandBuffer cmd) { record(cmd, nullptr); });
  mLengths = gpu::kLengthsKeep;
  mFormedStrands = formed;
}

std::vector<engine::PassTime> WispFormation::run() {
  mContext.submitAndWait([&](VkCommandBuffer cmd) {
    mTimer.begin(cmd);
    record(cmd, &mTimer);
  });
  return mTimer.passTimes();
}

} // namespace hs::compute
