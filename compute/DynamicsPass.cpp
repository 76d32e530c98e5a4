#include "DynamicsPass.h"

#include "DynamicsBuffers.h"
#include "ForceFieldBuffers.h"
#include "HairBuffers.h"
#include "HeadDistanceBuffers.h"
#include "hair_shared.h"
#include "spirv/dynamics_comp.h"

namespace hs::compute {

namespace {
constexpr VkDescriptorType kStorage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
constexpr VkDescriptorType kUniform = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;

const engine::BufferBinding kDynamicsBindings[] = {
    {gpu::kBindingDynamicsWisps, kStorage},     {gpu::kBindingDynamicsMasses, kStorage},
    {gpu::kBindingDynamicsRest, kStorage},      {gpu::kBindingDynamicsRootFrames, kStorage},
    {gpu::kBindingDynamicsParams, kUniform},    {gpu::kBindingDynamicsSdfGrid, kUniform},
    {gpu::kBindingDynamicsSdfValues, kStorage}, {gpu::kBindingDynamicsFieldGrid, kUniform},
    {gpu::kBindingDynamicsFieldForces, kStorage}};

struct SweepPush {
  std::uint32_t sweeps;
};

void dispatchWisps(VkCommandBuffer cmd, const engine::ComputePipeline& pipeline, const engine::DescriptorSet& set,
                   std::uint32_t wisps) {
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.pipeline());
  const VkDescriptorSet handle = set.handle();
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.layout(), 0, 1, &handle, 0, nullptr);
  vkCmdDispatch(cmd, engine::divideRoundUp(wisps, gpu::kWorkgroupSize), 1, 1);
}
} // namespace

DynamicsPass::DynamicsPass(const engine::Context& context, const HairBuffers& hair, const DynamicsBuffers& d,
                           const HeadDistanceBuffers& head, const ForceFieldBuffers& field, std::uint32_t sweeps)
    : mPipeline(context, dynamics_comp_spv, kDynamicsBindings, sizeof(SweepPush)),
      mSet(context, mPipeline.setLayout(),
           std::initializer_list<engine::BoundBuffer>{
               {kDynamicsBindings[0], &hair.wisps}, {kDynamicsBindings[1], &d.masses},
               {kDynamicsBindings[2], &d.rest},     {kDynamicsBindings[3], &d.rootFrames},
               {kDynamicsBindings[4], &d.params},   {kDynamicsBindings[5], &head.grid},
               {kDynamicsBindings[6], &head.values}, {kDynamicsBindings[7], &field.grid},
               {kDynamicsBindings[8], &field.forces}}),
      mWispCount(hair.wispCount), mSweeps(sweeps) {}

void DynamicsPass::record(VkCommandBuffer cmd) const {
  const SweepPush push{mSweeps};
  vkCmdPushConstants(cmd, mPipeline.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
  dispatchWisps(cmd, mPipeline, mSet, mWispCount);
}

} // namespace hs::compute
