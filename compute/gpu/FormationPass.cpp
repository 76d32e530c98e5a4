#include "FormationPass.h"

#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "HairBuffers.h"
#include "formation_kernels.h"
#include "hair_shared.h"
#include "spirv/fuzziness_comp.h"
#include "spirv/imitator_offsets_comp.h"
#include "spirv/skeleton_frames_comp.h"
#include "spirv/spiral_roots_comp.h"
#include "spirv/spline_expand_comp.h"

namespace hs::compute {

namespace {

constexpr VkDescriptorType kStorage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
constexpr VkDescriptorType kUniform = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;

// One buffer a kernel binds: the binding of the shared header and which of the hair's buffers.
struct Slot {
  engine::BufferBinding binding;
  engine::Buffer HairBuffers::*buffer;
};

struct FormationKernel {
  Pass pass;
  std::span<const std::uint32_t> spirv;
  bool perWisp; // one invocation per wisp, else per strand
  std::vector<Slot> slots;
};

// The buffers of every kernel, from the lists its GLSL declares them from (formation_kernels.h).
#define HS_PATCH() Slot{{gpu::kBindingPatch, kUniform}, &HairBuffers::patch},
#define HS_BUFFER(slot, access, Type, name) Slot{{gpu::slot, kStorage}, &HairBuffers::name},
const std::vector<FormationKernel>& formationKernels() {
  static const std::vector<FormationKernel> kernels{
      {Pass::SpiralRoots, spiral_roots_comp_spv, false, {HS_SPIRAL_ROOTS_BUFFERS}},
      {Pass::SkeletonFrames, skeleton_frames_comp_spv, true, {HS_SKELETON_FRAMES_BUFFERS}},
      {Pass::ImitatorOffsets, imitator_offsets_comp_spv, false, {HS_IMITATOR_OFFSETS_BUFFERS}},
      {Pass::Fuzziness, fuzziness_comp_spv, false, {HS_FUZZINESS_BUFFERS}},
      {Pass::SplineExpand, spline_expand_comp_spv, false, {HS_SPLINE_EXPAND_BUFFERS}},
  };
  return kernels;
}
#undef HS_BUFFER
#undef HS_PATCH

const FormationKernel& kernelOf(Pass pass) {
  for (const FormationKernel& k : formationKernels())
    if (k.pass == pass) return k;
  throw std::invalid_argument("FormationPass: \"" + std::string(passName(pass)) + "\" is not a formation kernel");
}

ComputePass makePass(const engine::Context& context, const HairBuffers& buffers, const FormationKernel& kernel) {
  std::vector<engine::BoundBuffer> bound;
  for (const Slot& slot : kernel.slots) bound.push_back({slot.binding, &(buffers.*slot.buffer)});
  return ComputePass(context, kernel.spirv, bound, sizeof(gpu::FormationPush));
}

} // namespace

FormationPass::FormationPass(const engine::Context& context, const HairBuffers& buffers, Pass pass)
    : mKernel(pass), mPass(makePass(context, buffers, kernelOf(pass))),
      mCount(kernelOf(pass).perWisp ? buffers.wispCount : buffers.strandCount) {}

void FormationPass::record(VkCommandBuffer cmd) const {
  mPass.dispatch(cmd, mCount, gpu::FormationPush{mCount, 0, 0, 0});
}

} // namespace hs::compute
