#include "KeyFramePlayer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "DynamicsBuffers.h"
#include "DynamicsPass.h"
#include "ForceFieldPass.h"
#include "PreparedScene.h"
#include "WispFormation.h"

namespace hs::compute {

namespace {
constexpr float kMinHybridPull = 0.001f; // the pull per sub-step the weight interpolates from, at the least
} // namespace

PhysicsModel buildHybridModel(const HairLayout& layout, const PhysicsDesc& physics, float physicsWeight) {
  checkParameter(parameterRange("keyFrames.physicsWeight"), physicsWeight);
  PhysicsModel model;
  model.params = dynamicsParams(physics, layout.wispCount()); // every physics.* range
  // Geometric in the weight: each halving of the pull doubles what gravity and the wind can do to
  // the path, so the weight reads evenly from 0 (the path itself, pull 1) to 1 (the scene's pull).
  model.params.shapeStiffness =
      physicsWeight >= 1.0f ? physics.shapeStiffness
                            : std::pow(std::max(physics.shapeStiffness, kMinHybridPull), physicsWeight);
  model.sweeps = physics.lengthIterations;
  model.masses.reserve(layout.controlPoints.size());
  for (const gpu::ControlPointGpu& c : layout.controlPoints) {
    const glm::vec4 p(glm::vec3(c.position), 0.0f);
    model.masses.push_back({p, p});
  }
  model.rest.resize(layout.controlPoints.size()); // written by keyframe_hybrid.comp every frame
  const gpu::FrameGpu axes{glm::vec4(1, 0, 0, 0), glm::vec4(0, 1, 0, 0), glm::vec4(0, 0, 1, 0)};
  model.rootFrames.assign(layout.wisps.size(), axes);
  model.axisPieces = layout.wisps.size();
  return model;
}

namespace {

PhysicsModel& withField(PhysicsModel& m, bool on) {
  m.params.useForceField = on ? 1u : 0u;
  return m;
}

const KeyFrameTimeline& timelineOf(const PreparedScene& prepared) {
  if (!prepared.keyFrames) throw std::invalid_argument("key-frame playback: the scene has no key frames");
  return *prepared.keyFrames;
}

} // namespace

KeyFramePlayer::Hybrid::Hybrid(const engine::Context& context, const PreparedScene& prepared, const Scene& scene,
                               const WispFormation& formation, const HeadDistanceBuffers& head)
    : model(buildHybridModel(prepared.layout, scene.physics, scene.keyFrames.physicsWeight)),
      buffers(context, withField(model, !prepared.forceSegments.empty())),
      field(context, prepared.forceGrid, prepared.forceSegments, scene.physics.fieldFalloffCells),
      dynamics(context, formation.buffers(), buffers, head, field.buffers(), model.sweeps,
               prepared.layout.longestSkeleton(), true) {}

KeyFramePlayer::KeyFramePlayer(const engine::Context& context, const PreparedScene& prepared, const Scene& scene,
                               const WispFormation& formation, const HeadDistanceBuffers& head,
                               std::uint32_t firstTrack)
    : mTimeline(timelineOf(prepared)),
      mFrameSeconds(1.0f / scene.physics.frameRate),
      mTransitions(engine::createStorageBuffer(context, mTimeline.transitions, "key transitions")),
      mKeyNodes(engine::createStorageBuffer(context, mTimeline.keyNodes, "key nodes")),
      mHybrid(scene.keyFrames.physicsWeight > 0.0f ? std::make_unique<Hybrid>(context, prepared, scene, formation, head)
                                                   : nullptr),
      mInterpolate(context,
                   KeyFrameBuffers{&formation.buffers().patch, &mTransitions, &mKeyNodes,
                                   &formation.buffers().controlPoints, &formation.buffers().wisps, &head,
                                   mHybrid ? &mHybrid->buffers.masses : nullptr,
                                   mHybrid ? &mHybrid->buffers.rest : nullptr,
                                   mHybrid ? &mHybrid->buffers.rootFrames : nullptr},
                   mTimeline.trackCount(), mTimeline.transitionCount(), mTimeline.nodesPerKey, firstTrack,
                   scene.physics.collisionMargin) {}

KeyFramePlayer::~KeyFramePlayer() = default;

const ForceFieldPass* KeyFramePlayer::field() const { return mHybrid ? &mHybrid->field : nullptr; }

} // namespace hs::compute
