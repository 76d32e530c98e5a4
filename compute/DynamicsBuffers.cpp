#include "DynamicsBuffers.h"

namespace hs::compute {

namespace {
constexpr VkBufferUsageFlags kStorage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;

template <typename T>
engine::Buffer upload(const engine::Context& context, const std::vector<T>& data, const char* name) {
  engine::checkStorageRange(context, data.size() * sizeof(T), name);
  return engine::createDeviceBuffer(context, std::span<const T>(data), kStorage, name);
}
} // namespace

DynamicsBuffers::DynamicsBuffers(const engine::Context& context, const PhysicsModel& model)
    : masses(upload(context, model.masses, "masses")), rest(upload(context, model.rest, "mass rest data")),
      rootFrames(upload(context, model.rootFrames, "root frames")),
      params(engine::createDeviceBuffer(context, &model.params, sizeof(model.params),
                                        VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, "dynamics parameters")) {}

void DynamicsBuffers::reset(const engine::Context& context, const PhysicsModel& model) {
  engine::uploadBuffer(context, masses, model.masses.data(), model.masses.size() * sizeof(gpu::MassGpu));
}

} // namespace hs::compute
