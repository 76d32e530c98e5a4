// The device copy of a HeadDistanceField: its GridGpu as a uniform buffer and its corner values as a
// storage buffer, uploaded once. Separate from any pass so that every kernel that samples the head
// (collision now, the dynamics later) binds the same two buffers at its own binding indices.
#pragma once

#include <cstdint>

#include "Buffer.h"
#include "hair_shared.h"

namespace hs::engine {
class Context;
}

namespace hs::compute {

class HeadDistanceField;

struct HeadDistanceBuffers {
  HeadDistanceBuffers(const engine::Context& context, const HeadDistanceField& field);

  gpu::GridGpu gridInfo{}; // what `grid` holds, for host-side bookkeeping
  engine::Buffer grid;     // uniform GridGpu (bind as VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER)
  engine::Buffer values;   // float[] corner values (bind as VK_DESCRIPTOR_TYPE_STORAGE_BUFFER)

  std::uint64_t deviceBytes() const { return grid.size() + values.size(); }
};

} // namespace hs::compute
