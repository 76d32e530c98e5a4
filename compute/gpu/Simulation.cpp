#include "Simulation.h"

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
    : mModel(makeModel(prepared, scene, field, prepared.forceSegments.size())),
      mFrameSeconds(1.0f / scene.physics.frameRate),
      mBuffers(context, mModel),
      mField(context, prepared.forceGrid, prepared.forceSegments, scene.physics.fieldFalloffCells),
      mDynamics(context, formation.buffers(), mBuffers, head, mField.buffers(), mModel.sweeps,
                prepared.layout.longestSkeleton()) {}

} // namespace hs::compute
