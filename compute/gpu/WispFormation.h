// Wisp formation on the GPU (§3.5): from captured skeletons to every strand's render points, as a
// straight list of passes. This is the one place that orders the formation passes and places the
// barriers between them.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include <vulkan/vulkan.h>

#include "FormationPass.h"
#include "GpuTimer.h"
#include "HairBuffers.h"
#include "HeadCollisionPass.h"

namespace hs::compute {

// How the strands are formed after the skeleton frames.
enum class FormationMethod {
  Separate, // imitator offsets -> fuzziness -> spline expand -> head collision, four passes
  Fused,    // one strand formation pass (the default)
};

class WispFormation {
public:
  // The method every formation built from then on uses (a bench variant; the results agree to
  // rounding, FormationLockstepTest).
  static void setMethod(FormationMethod method);
  static FormationMethod method();

  // With `head`, render points are finally pushed out of the head by `collisionMargin`
  // (HeadCollisionPass), so no rendered point ends inside it; `head` must outlive this object.
  // `capacity` leaves room in the point buffers for skeletons that grow later (the layout's wisp and
  // strand counts stay: every pass dispatches over them).
  WispFormation(const engine::Context& context, const HairLayout& layout, const ScalpPatch& patch,
                const HeadDistanceBuffers* head = nullptr, float collisionMargin = 0.0f,
                const HairCapacity& capacity = {});

  // Records all passes: the skeleton frames, then the strands with their roots. With a timer, a
  // timestamp after each (named from Passes.h). Ends with the render points written.
  void record(VkCommandBuffer cmd, engine::GpuTimer* timer) const;
  // The two steps of record(); animation frames record only what moved:
  // - the skeleton frames, from the skeletons and their roots' (u,v), with the barrier after them
  //   (the hybrid's dynamics write them instead, DynamicsPass);
  void recordFrames(VkCommandBuffer cmd, engine::GpuTimer* timer) const;
  // - the strands: strand points and render points, out of the head. `placeRoots`: the roots moved
  //   (key frames) or were never placed (a first frame): placed again on the patch (by the fused
  //   strand formation itself, else by the spiral-roots pass first); else they are read.
  void recordStrands(VkCommandBuffer cmd, engine::GpuTimer* timer, bool placeRoots) const;
  // The passes recordFrames() (when `frames`) and recordStrands(placeRoots) record, appended to
  // `passes` in order.
  void appendPasses(std::vector<Pass>& passes, bool frames, bool placeRoots) const;
  // Records, submits and waits; returns the GPU time of each pass.
  std::vector<engine::PassTime> run();

  // Forms the hairstyle once as its buffers hold it now (at rest), recording every strand's
  // segment lengths, and from then on keeps every formed strand's control points at those distances
  // (kLengthsKeep, strand_lengths.glsl): in motion, strands bend but do not stretch.
  void keepRestLengths();
  // Strands as the skeletons and carried offsets make them, stretched or not (a study variant, to
  // measure what keeping the lengths changes).
  void releaseLengths() { mLengths = gpu::kLengthsFree; }
  bool keepsLengths() const { return mLengths == gpu::kLengthsKeep; }

  // Forms only the strands a level of detail draws (HairBuffers::levels; the fused formation only:
  // the four separate passes form every strand). 1: all.
  void setLevel(float level) { mFormedStrands = mBuffers.levels.drawnAt(level); }

  const HairBuffers& buffers() const { return mBuffers; }
  // One strand formation pass instead of four.
  bool fused() const { return mFused != nullptr; }

private:
  const engine::Context& mContext;
  HairBuffers mBuffers;
  FormationPass mSpiralRoots;
  FormationPass mSkeletonFrames;
  FormationPass mImitatorOffsets;
  FormationPass mFuzziness;
  FormationPass mSplineExpand;
  std::optional<HeadCollisionPass> mCollision;
  std::unique_ptr<StrandFormationPass> mFused;
  std::uint32_t mFormedStrands = UINT32_MAX;
  std::uint32_t mLengths = gpu::kLengthsFree;
  engine::GpuTimer mTimer;
};

} // namespace hs::compute
