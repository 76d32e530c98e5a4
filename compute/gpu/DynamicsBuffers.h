// Device buffers of the simulation state: masses (position and previous position), their rest data
// and the fixed root frames, uploaded from a PhysicsModel, and the parameters as a uniform.
#pragma once

#include "Buffer.h"
#include "PhysicsModel.h"

namespace hs::compute {

struct DynamicsBuffers {
  DynamicsBuffers(const engine::Context& context, const PhysicsModel& model);

  engine::Buffer masses;     // MassGpu[], read and written by DynamicsPass
  engine::Buffer rest;       // MassRestGpu[]
  engine::Buffer rootFrames; // FrameGpu[] per wisp
  engine::Buffer params;     // uniform DynamicsParamsGpu
};

} // namespace hs::compute
