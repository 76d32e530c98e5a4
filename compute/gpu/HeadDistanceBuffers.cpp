#include "HeadDistanceBuffers.h"

#include <span>

#include "Context.h"
#include "HeadDistanceField.h"

namespace hs::compute {

std::vector<glm::vec4> headDistanceCells(const HeadDistanceField& field) {
  const gpu::GridGpu& g = field.grid();
  const std::vector<float>& v = field.values();
  const auto corner = [&](std::uint32_t x, std::uint32_t y, std::uint32_t z) {
    return v[(std::size_t{z} * (g.cellsY + 1u) + y) * (g.cellsX + 1u) + x];
  };
  std::vector<glm::vec4> cells;
  cells.reserve(2 * std::size_t{g.cellsX} * g.cellsY * g.cellsZ);
  for (std::uint32_t z = 0; z < g.cellsZ; ++z)
    for (std::uint32_t y = 0; y < g.cellsY; ++y)
      for (std::uint32_t x = 0; x < g.cellsX; ++x)
        for (std::uint32_t dz = 0; dz < 2; ++dz)
          cells.emplace_back(corner(x, y, z + dz), corner(x + 1, y, z + dz), corner(x, y + 1, z + dz),
                             corner(x + 1, y + 1, z + dz));
  return cells;
}

HeadDistanceBuffers::HeadDistanceBuffers(const engine::Context& context, const HeadDistanceField& field)
    : gridInfo(field.grid()),
      grid(engine::createDeviceBuffer(context, &field.grid(), sizeof(gpu::GridGpu),
                                      VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, "head distance grid")),
      cells(engine::createDeviceBuffer(context, std::span<const glm::vec4>(headDistanceCells(field)),
                                       VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT, "head distance cells")) {}

namespace {
constexpr gpu::GridGpu kNoHeadGrid{glm::vec4(0.0f), glm::vec4(1.0f, 1.0f, 1.0f, 1.0f), 1u, 1u, 1u, 0u};
constexpr glm::vec4 kNoHeadCells[2] = {glm::vec4(1.0f), glm::vec4(1.0f)};
} // namespace

HeadDistanceBuffers::HeadDistanceBuffers(const engine::Context& context)
    : gridInfo(kNoHeadGrid),
      grid(engine::createDeviceBuffer(context, &kNoHeadGrid, sizeof(kNoHeadGrid), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                      "no head: distance grid")),
      cells(engine::createDeviceBuffer(context, std::span<const glm::vec4>(kNoHeadCells),
                                       VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT, "no head: distance cells")) {}

} // namespace hs::compute
