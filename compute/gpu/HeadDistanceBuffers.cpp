#include "HeadDistanceBuffers.h"

#include <span>

#include "Context.h"
#include "HeadDistanceField.h"

namespace hs::compute {

HeadDistanceBuffers::HeadDistanceBuffers(const engine::Context& context, const HeadDistanceField& field)
    : gridInfo(field.grid()),
      grid(engine::createDeviceBuffer(context, &field.grid(), sizeof(gpu::GridGpu),
                                      VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, "head distance grid")),
      values([&] {
        const std::uint64_t bytes = field.values().size() * sizeof(float);
        engine::checkStorageRange(context, bytes, "head distance values");
        return engine::createDeviceBuffer(context, std::span<const float>(field.values()),
                                          VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT, "head distance values");
      }()) {}

} // namespace hs::compute
