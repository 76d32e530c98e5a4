// The five formation kernels (§3.5) share one shape: a pipeline over some of the hair's buffers and
// one invocation per strand (or per wisp) with the formation's push constants. So they are one class,
// built from the kernel's row of the formation table (FormationPass.cpp): its shader, the buffers it
// binds and what it runs over.
//   spiral roots      every strand's root on the Archimedes spiral around its wisp's root
//   skeleton frames   rotation-minimising frames along every skeleton (one invocation per wisp)
//   imitator offsets  imitator control points from the skeleton plus carried, closeness-scaled offsets
//   fuzziness         seeded perturbation of imitator control points inside their fuzziness spheres
//   spline expand     centripetal Catmull-Rom expansion of every strand into render points
#pragma once

#include <array>
#include <cstdint>
#include <memory>

#include <vulkan/vulkan.h>

#include "ComputePass.h"
#include "Passes.h"
#include "hair_shared.h"

namespace hs::compute {

struct HairBuffers;
struct HeadDistanceBuffers;

// The fused strand formation (strand_formation.comp): spiral roots (each strand's, placed and
// written, or read when they have not moved), imitator offsets, fuzziness, spline expansion and,
// with a head, the render points' head collision, one invocation per strand, each render point
// written once, formed and explicit strands alike. Without a head it binds a one-cell stand-in grid
// (HeadDistanceBuffers without a field) and does not collide.
class StrandFormationPass {
public:
  StrandFormationPass(const engine::Context& context, const HairBuffers& buffers, const HeadDistanceBuffers* head,
                      float margin);
  StrandFormationPass(const StrandFormationPass&) = delete;
  StrandFormationPass& operator=(const StrandFormationPass&) = delete;
  ~StrandFormationPass();
  // Forms the first `strands` of the level-of-detail order (HairBuffers::levels), all by default,
  // doing `lengths` (kLengthsFree, kLengthsRecord, kLengthsKeep) with their segment lengths;
  // `placeRoots`: places every formed strand's root on the patch (and writes it), else reads the
  // roots placed before (one pipeline each: the kernel is specialized for it).
  void record(VkCommandBuffer cmd, bool placeRoots = true, std::uint32_t strands = UINT32_MAX,
              std::uint32_t lengths = gpu::kLengthsFree) const;

private:
  // The kernel specialized for one way of forming (kExplicitStrands, kPlaceRoots, kLengths): lavapipe
  // runs a branch's body whether it is taken or not, so each variant compiles out what it does not
  // do. Built the first time it is recorded: a hairstyle at rest never builds the physics' variants.
  const ComputePass& variant(bool placeRoots, std::uint32_t lengths) const;

  const engine::Context& mContext;
  const HairBuffers& mBuffers;
  std::unique_ptr<HeadDistanceBuffers> mNoHead; // bound when there is no head
  const HeadDistanceBuffers& mHead;
  mutable std::array<std::unique_ptr<ComputePass>, 6> mVariants; // [placeRoots][lengths]
  std::uint32_t mCount;
  float mMargin;
  std::uint32_t mCollide; // kCollideNone, kCollideEverything or kCollideControlPoints
};

class FormationPass {
public:
  // `pass` is one of Pass::SpiralRoots, SkeletonFrames, ImitatorOffsets, Fuzziness, SplineExpand
  // (std::invalid_argument otherwise). The fuzziness pass, given `head` (which must outlive it),
  // pushes the control points it keeps at their rest lengths out of the head by `margin`.
  FormationPass(const engine::Context& context, const HairBuffers& buffers, Pass pass,
                const HeadDistanceBuffers* head = nullptr, float margin = 0.0f);
  ~FormationPass();
  FormationPass(const FormationPass&) = delete;
  FormationPass& operator=(const FormationPass&) = delete;
  // `lengths`: what the fuzziness pass does with the strands' segment lengths (hair_shared.h).
  void record(VkCommandBuffer cmd, std::uint32_t lengths = gpu::kLengthsFree) const;
  Pass pass() const { return mKernel; }

private:
  Pass mKernel;
  std::unique_ptr<HeadDistanceBuffers> mNoHead; // before mPass: bound by the fuzziness pass without a head
  ComputePass mPass;
  std::uint32_t mCount;
  float mMargin;
  bool mCollide;
};

} // namespace hs::compute
