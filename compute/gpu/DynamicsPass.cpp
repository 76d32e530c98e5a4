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

} // namespace

DynamicsPass::DynamicsPass(const engine::Context& context, const HairBuffers& hair, const DynamicsBuffers& d,
                           const HeadDistanceBuffers& head, const ForceFieldBuffers& field, std::uint32_t sweeps)
    : mPass(context, dynamics_comp_spv,
            std::initializer_list<engine::BoundBuffer>{
               {kDynamicsBindings[0], &hair.wisps}, {kDynamicsBindings[1], &d.masses},
               {kDynamicsBindings[2], &d.rest},     {kDynamicsBindings[3], &d.rootFrames},
               {kDynamicsBindings[4], &d.params},   {kDynamicsBindings[5], &head.grid},
               {kDynamicsBindings[6], &head.values}, {kDynamicsBindings[7], &field.grid},
               {kDynamicsBindings[8], &field.forces}},
            sizeof(gpu::DynamicsPush)),
      mWispCount(hair.wispCount), mSweeps(sweeps) {}

void DynamicsPass::record(VkCommandBuffer cmd) const { mPass.dispatch(cmd, mWispCount, gpu::DynamicsPush{mSweeps, 0, 0, 0}); }

} // namespace hs::compute
