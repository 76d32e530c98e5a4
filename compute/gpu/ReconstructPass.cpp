#include "ReconstructPass.h"

#include "DynamicsBuffers.h"
#include "HairBuffers.h"
#include "hair_shared.h"
#include "spirv/reconstruct_comp.h"

namespace hs::compute {

namespace {
constexpr VkDescriptorType kStorage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
constexpr VkDescriptorType kUniform = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;

const engine::BufferBinding kReconstructBindings[] = {
    {gpu::kBindingDynamicsWisps, kStorage},      {gpu::kBindingDynamicsMasses, kStorage},
    {gpu::kBindingDynamicsRest, kStorage},       {gpu::kBindingDynamicsRootFrames, kStorage},
    {gpu::kBindingDynamicsParams, kUniform},     {gpu::kBindingDynamicsControlPoints, kStorage}};

} // namespace

ReconstructPass::ReconstructPass(const engine::Context& context, const HairBuffers& hair, const DynamicsBuffers& d)
    : mPass(context, reconstruct_comp_spv,
            std::initializer_list<engine::BoundBuffer>{
               {kReconstructBindings[0], &hair.wisps}, {kReconstructBindings[1], &d.masses},
               {kReconstructBindings[2], &d.rest},     {kReconstructBindings[3], &d.rootFrames},
               {kReconstructBindings[4], &d.params},   {kReconstructBindings[5], &hair.controlPoints}},
            0),
      mWispCount(hair.wispCount) {}

void ReconstructPass::record(VkCommandBuffer cmd) const { mPass.dispatch(cmd, mWispCount); }

} // namespace hs::compute
