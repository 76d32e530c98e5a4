// What every compute pass shares: a pipeline from embedded SPIR-V, its descriptor set over the
// buffers it uses, and a bounded 1D dispatch with the pass's push constants. Passes own one of
// these; their record() only records, never submits and never places barriers.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "ComputePipeline.h"
#include "DescriptorSet.h"
#include "hair_shared.h"

namespace hs::compute {

class ComputePass {
public:
  // `workgroupSize`: the pass's own size when no variant is set (below). `constants`: the values
  // of the shader's specialization constants 1, 2, ... (0 is the workgroup size).
  ComputePass(const engine::Context& context, std::span<const std::uint32_t> spirv,
              std::span<const engine::BoundBuffer> buffers, std::uint32_t pushConstantBytes,
              std::uint32_t workgroupSize = gpu::kWorkgroupSize, std::span<const std::uint32_t> constants = {});

  // A kernel variant for studies (`hairsketch bench --workgroup-size`): the workgroup size of every
  // pass built after the call whose shader declares it as specialization constant 0
  // (local_size_x_id = 0); other shaders keep their own. 0 restores each pass's own size. Results
  // do not depend on it: every kernel works on one strand (or wisp, or cell) per invocation.
  static void setWorkgroupSize(std::uint32_t size);
  static std::uint32_t workgroupSize();
  // The size this pass dispatches with.
  std::uint32_t passWorkgroupSize() const { return mWorkgroupSize; }

  // Binds and dispatches enough workgroups for `invocations` (none for 0), with `push` as the push
  // constants (its size must be the one given to the constructor). More workgroups than the
  // device's maxComputeWorkGroupCount[0] throw std::length_error naming both.
  template <typename Push>
  void dispatch(VkCommandBuffer cmd, std::uint32_t invocations, const Push& push) const {
    dispatch(cmd, invocations, &push, sizeof(Push));
  }
  void dispatch(VkCommandBuffer cmd, std::uint32_t invocations) const { dispatch(cmd, invocations, nullptr, 0); }

private:
  void dispatch(VkCommandBuffer cmd, std::uint32_t invocations, const void* push, std::uint32_t bytes) const;
  static std::vector<engine::BufferBinding> slots(std::span<const engine::BoundBuffer> buffers);

  std::uint32_t mWorkgroupSize;              // before mPipeline: the pipeline is specialized with it
  std::vector<std::uint32_t> mSpecialization; // the workgroup size, then the pass's constants
  engine::ComputePipeline mPipeline;
  engine::DescriptorSet mSet;
  std::uint32_t mPushBytes;
  std::uint32_t mMaxGroups; // maxComputeWorkGroupCount[0]
};

} // namespace hs::compute
