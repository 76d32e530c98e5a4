#include "Simulation.h"

#include "Barriers.h"
#include "ForceField.h"
#include "HeadDistanceBuffers.h"
#include "HeadDistanceField.h"
#include "PreparedScene.h"
#include "WispFormation.h"

namespace hs::compute {

namespace {

PhysicsModel makeModel(const PreparedScene& prepared, const Scene& scene, const HeadDistanceField& field,
                       std::size_t forceSegments) {
  const float margin = scene.physics.collisionMargin;
  PhysicsModel model = buildPhysicsModel(prepared.layout, prepared.wisps, prepared.patch, *prepared.head,
                                         scene.physics,
                                         [&field, margin](glm::vec3 p) { return field.pushOutside(p, margin); });
  model.params.useForceField = forceSegments > 0 ? 1u : 0u;
  return model;
}

} // namespace

Simulation::Simulation(const engine::Context& context, const PreparedScene& prepared, const Scene& scene,
                       const WispFormation& formation, const HeadDistanceField& field,
                       const HeadDistanceBuffers& head)
    : mFormation(formation),
      mModel(makeModel(prepared, scene, field, prepared.forceSegments.size())),
      mFrameSeconds(1.0f / scene.physics.frameRate),
      mBuffers(context, mModel),
      mField(context, prepared.forceGrid, prepared.forceSegments, scene.physics.fieldFalloffCells),
      mDynamics(context, formation.buffers(), mBuffers, head, mField.buffers(), mModel.sweeps),
      mReconstruct(context, formation.buffers(), mBuffers) {}

void Simulation::recordFrame(VkCommandBuffer cmd, engine::GpuTimer* timer, std::uint32_t frame) const {
  auto mark = [&](const char* name) {
    if (timer) timer->mark(cmd, name);
  };
  if (frame == 0) {
    mFormation.recordRoots(cmd, timer); // the roots never move afterwards
    engine::computeToCompute(cmd);
  }
  mField.record(cmd, static_cast<float>(frame) * mFrameSeconds); // the GSFS field at this time
  mark("force field");
  engine::computeToCompute(cmd);
  mDynamics.record(cmd);    // masses: every sub-step of the frame
  mark("dynamics");
  engine::computeToCompute(cmd);
  mReconstruct.record(cmd); // skeleton control points from masses + details
  mark("reconstruct");
  engine::computeToCompute(cmd);
  mFormation.recordFollowers(cmd, timer); // imitators, fuzziness, render points, collision
}

} // namespace hs::compute
