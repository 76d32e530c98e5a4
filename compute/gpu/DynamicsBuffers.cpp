#include "DynamicsBuffers.h"

namespace hs::compute {

DynamicsBuffers::DynamicsBuffers(const engine::Context& context, const PhysicsModel& model)
    : masses(engine::createStorageBuffer(context, model.masses, "masses")), rest(engine::createStorageBuffer(context, model.rest, "mass rest data")),
      rootFrames(engine::createStorageBuffer(context, model.rootFrames, "root frames")),
      params(engine::createDeviceBuffer(context, &model.params, sizeof(model.params),
                                        VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, "dynamics parameters")) {}


} // namespace hs::compute
