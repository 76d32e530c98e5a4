#include "FormationPass.h"

#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "Buffer.h"
#include "HairBuffers.h"
#include "HeadCollisionPass.h"
#include "HeadDistanceBuffers.h"
#include "KernelBindings.h"
#include "spirv/fuzziness_comp.h"
#include "spirv/imitator_offsets_comp.h"
#include "spirv/skeleton_frames_comp.h"
#include "spirv/spiral_roots_comp.h"
#include "spirv/spline_expand_comp.h"
#include "spirv/strand_formation_comp.h"

namespace hs::compute {

namespace {

struct FormationKernel {
  Pass pass;
  std::span<const std::uint32_t> spirv;
  bool perWisp; // one invocation per wisp, else per strand
};

constexpr FormationKernel kKernels[] = {
    {Pass::SpiralRoots, spiral_roots_comp_spv, false},   {Pass::SkeletonFrames, skeleton_frames_comp_spv, true},
    {Pass::ImitatorOffsets, imitator_offsets_comp_spv, false}, {Pass::Fuzziness, fuzziness_comp_spv, false},
    {Pass::SplineExpand, spline_expand_comp_spv, false},
};

[[noreturn]] void notAFormationKernel(Pass pass) {
  throw std::invalid_argument("FormationPass: \"" + std::string(passName(pass)) + "\" is not a formation kernel");
}

const FormationKernel& kernelOf(Pass pass) {
  for (const FormationKernel& k : kKernels)
    if (k.pass == pass) return k;
  notAFormationKernel(pass);
}

// The kernel's buffers, from the list its GLSL declares them from (kernel_bindings.h).
std::vector<engine::BoundBuffer> boundBuffers(Pass pass, const HairBuffers& b, const HeadDistanceBuffers* head) {
  const engine::Buffer *scalp = &b.patch, *wisps = &b.wisps, *controlPoints = &b.controlPoints, *strands = &b.strands,
                       *roots = &b.roots, *frames = &b.frames, *strandPoints = &b.strandPoints,
                       *renderPoints = &b.renderPoints, *explicitOffsets = &b.explicitOffsets,
                       *strandRestLengths = &b.strandRestLengths, *sdfGrid = head ? &head->grid : nullptr,
                       *sdfCells = head ? &head->cells : nullptr;
  switch (pass) {
  case Pass::SpiralRoots: return {HS_SPIRAL_ROOTS_BUFFERS};
  case Pass::SkeletonFrames: return {HS_SKELETON_FRAMES_BUFFERS};
  case Pass::ImitatorOffsets: return {HS_IMITATOR_OFFSETS_BUFFERS};
  case Pass::Fuzziness: return {HS_FUZZINESS_BUFFERS};
  case Pass::SplineExpand: return {HS_SPLINE_EXPAND_BUFFERS};
  default: notAFormationKernel(pass);
  }
}

} // namespace

FormationPass::FormationPass(const engine::Context& context, const HairBuffers& buffers, Pass pass,
                             const HeadDistanceBuffers* head, float margin)
    : mKernel(pass),
      mNoHead(pass == Pass::Fuzziness && !head ? std::make_unique<HeadDistanceBuffers>(context) : nullptr),
      mPass(context, kernelOf(pass).spirv, boundBuffers(pass, buffers, head ? head : mNoHead.get()),
            sizeof(gpu::FormationPush), kernelOf(pass).perWisp ? gpu::kWispWorkgroupSize : gpu::kWorkgroupSize),
      mCount(kernelOf(pass).perWisp ? buffers.wispCount : buffers.strandCount), mMargin(margin),
      mCollide(pass == Pass::Fuzziness && head != nullptr) {}

FormationPass::~FormationPass() = default;

void FormationPass::record(VkCommandBuffer cmd, std::uint32_t lengths) const {
  mPass.dispatch(cmd, mCount, gpu::FormationPush{mCount, mMargin, mCollide ? 1u : 0u, 0u, lengths});
}

namespace {
std::vector<engine::BoundBuffer> strandFormationBuffers(const HairBuffers& b, const engine::Buffer& sdfGridBuffer,
                                                        const engine::Buffer& sdfCellsBuffer) {
  const engine::Buffer *scalp = &b.patch, *wisps = &b.wisps, *controlPoints = &b.controlPoints,
                       *strands = &b.strands, *roots = &b.roots, *rootTexels = &b.roots, *frames = &b.frames,
                       *strandPoints = &b.strandPoints, *renderPoints = &b.renderPoints,
                       *strandLevelOrder = &b.strandLevelOrder, *sdfGrid = &sdfGridBuffer, *sdfCells = &sdfCellsBuffer, *strandRestLengths = &b.strandRestLengths,
                       *explicitOffsets = &b.explicitOffsets;
  return {HS_STRAND_FORMATION_BUFFERS};
}

} // namespace

StrandFormationPass::StrandFormationPass(const engine::Context& context, const HairBuffers& buffers,
                                         const HeadDistanceBuffers* head, float margin)
    : mContext(context), mBuffers(buffers), mNoHead(head ? nullptr : std::make_unique<HeadDistanceBuffers>(context)),
      mHead(head ? *head : *mNoHead), mCount(buffers.strandCount), mMargin(margin),
      mCollide(!head                                                        ? gpu::kCollideNone
               : HeadCollisionPass::method() == CollisionMethod::Control ? gpu::kCollideControlPoints
                                                                          : gpu::kCollideEverything) {}

StrandFormationPass::~StrandFormationPass() = default;

const ComputePass& StrandFormationPass::variant(bool placeRoots, std::uint32_t lengths) const {
  if (lengths > gpu::kLengthsKeep)
    throw std::invalid_argument("StrandFormationPass: lengths must be kLengthsFree, kLengthsRecord or kLengthsKeep, got " +
                                std::to_string(lengths));
  std::unique_ptr<ComputePass>& pass = mVariants[(placeRoots ? 3u : 0u) + lengths];
  if (!pass) {
    const std::array<std::uint32_t, 3> constants{mBuffers.explicitStrands ? 1u : 0u, placeRoots ? 1u : 0u, lengths};
    pass = std::make_unique<ComputePass>(mContext, strand_formation_comp_spv,
                                         strandFormationBuffers(mBuffers, mHead.grid, mHead.cells),
                                         static_cast<std::uint32_t>(sizeof(gpu::FormationPush)), gpu::kWorkgroupSize,
                                         constants);
  }
  return *pass;
}

void StrandFormationPass::record(VkCommandBuffer cmd, bool placeRoots, std::uint32_t strands,
                                 std::uint32_t lengths) const {
  const std::uint32_t count = std::min(strands, mCount);
  if (count == 0) return;
  variant(placeRoots, lengths)
      .dispatch(cmd, count, gpu::FormationPush{count, mMargin, mCollide, count < mCount ? 1u : 0u, lengths});
}

} // namespace hs::compute
