#include "FormationPass.h"

#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "HairBuffers.h"
#include "KernelBindings.h"
#include "spirv/fuzziness_comp.h"
#include "spirv/imitator_offsets_comp.h"
#include "spirv/skeleton_frames_comp.h"
#include "spirv/spiral_roots_comp.h"
#include "spirv/spline_expand_comp.h"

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
std::vector<engine::BoundBuffer> boundBuffers(Pass pass, const HairBuffers& b) {
  const engine::Buffer *scalp = &b.patch, *wisps = &b.wisps, *controlPoints = &b.controlPoints, *strands = &b.strands,
                       *roots = &b.roots, *frames = &b.frames, *strandPoints = &b.strandPoints,
                       *renderPoints = &b.renderPoints, *explicitOffsets = &b.explicitOffsets;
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

FormationPass::FormationPass(const engine::Context& context, const HairBuffers& buffers, Pass pass)
    : mKernel(pass),
      mPass(context, kernelOf(pass).spirv, boundBuffers(pass, buffers), sizeof(gpu::FormationPush),
            kernelOf(pass).perWisp ? gpu::kWispWorkgroupSize : gpu::kWorkgroupSize),
      mCount(kernelOf(pass).perWisp ? buffers.wispCount : buffers.strandCount) {}

void FormationPass::record(VkCommandBuffer cmd) const {
  mPass.dispatch(cmd, mCount, gpu::FormationPush{mCount, 0, 0, 0});
}

} // namespace hs::compute
