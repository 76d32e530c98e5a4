#include "PhysicsModel.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "ScalpPatch.h"
#include "StrandDecomposition.h"
#include "reference/DynamicsReference.h"

namespace hs::compute {

namespace {

using glm::vec3;
using glm::vec4;

void checkRange(const char* name, float value, float lo, float hi) {
  if (!std::isfinite(value) || value < lo || value > hi)
    throw std::invalid_argument(std::string("physics.") + name + ": expected a number in [" + std::to_string(lo) +
                                ", " + std::to_string(hi) + "], got " + std::to_string(value));
}

// Local direction of each segment in its parent's frame, for a chain of masses.
std::vector<vec3> localDirections(std::span<const gpu::MassGpu> masses, const gpu::FrameGpu& root) {
  std::vector<vec3> positions;
  for (const auto& m : masses) positions.emplace_back(m.position);
  const auto frames = chainFrames(positions, root);
  std::vector<vec3> out(positions.size(), vec3(1, 0, 0));
  for (std::size_t j = 1; j < positions.size(); ++j) {
    const vec3 t(frames[j].tangent);
    out[j] = {glm::dot(t, vec3(frames[j - 1].tangent)), glm::dot(t, vec3(frames[j - 1].normal)),
              glm::dot(t, vec3(frames[j - 1].binormal))};
  }
  return out;
}

} // namespace

gpu::DynamicsParamsGpu dynamicsParams(const PhysicsDesc& p, std::uint32_t wispCount) {
  checkRange("frameRate", p.frameRate, 1.0f, 1000.0f);
  checkRange("damping", p.damping, 0.0f, 0.999f);
  checkRange("rootStiffness", p.rootStiffness, 0.0f, 1.0f);
  checkRange("bendStiffness", p.bendStiffness, 0.0f, 1.0f);
  checkRange("shapeStiffness", p.shapeStiffness, 0.0f, 1.0f);
  checkRange("friction", p.friction, 0.0f, 1.0f);
  checkRange("collisionMargin", p.collisionMargin, 0.0f, 1.0f);
  for (int i = 0; i < 3; ++i) checkRange("gravity", p.gravity[i], -1e5f, 1e5f);
  if (p.subSteps < 1 || p.subSteps > 64)
    throw std::invalid_argument("physics.subSteps: expected an integer in [1, 64], got " + std::to_string(p.subSteps));
  gpu::DynamicsParamsGpu g{};
  g.gravity = vec4(p.gravity, 0.0f);
  g.stepSeconds = 1.0f / (p.frameRate * static_cast<float>(p.subSteps));
  g.damping = p.damping;
  g.rootStiffness = p.rootStiffness;
  g.bendStiffness = p.bendStiffness;
  g.shapeStiffness = p.shapeStiffness;
  g.collisionMargin = p.collisionMargin;
  g.friction = p.friction;
  g.subSteps = p.subSteps;
  g.wispCount = wispCount;
  g.useForceField = 0;
  g.useCollision = 1;
  return g;
}

PhysicsModel buildPhysicsModel(const HairLayout& layout, const std::vector<CapturedWisp>& wisps,
                               const ScalpPatch& patch, const Head& head, const PhysicsDesc& physics,
                               const std::function<vec3(vec3)>& pushOut) {
  if (physics.lengthIterations < 1 || physics.lengthIterations > 64)
    throw std::invalid_argument("physics.lengthIterations: expected an integer in [1, 64], got " +
                                std::to_string(physics.lengthIterations));
  PhysicsModel model;
  model.params = dynamicsParams(physics, layout.wispCount());
  model.params.useCollision = pushOut ? 1u : 0u;
  model.sweeps = physics.lengthIterations;
  model.rest.resize(layout.controlPoints.size());
  model.masses.resize(layout.controlPoints.size());
  model.rootFrames.resize(layout.wisps.size());

  DecompositionOptions options;
  options.headMargin = physics.collisionMargin;
  std::vector<std::vector<vec3>> sketchedDirections(layout.wisps.size());
  for (std::size_t w = 0; w < layout.wisps.size(); ++w) {
    const gpu::WispGpu& g = layout.wisps[w];
    const Decomposition d = decomposeStrand(wisps[w].points, patch.normal(wisps[w].rootUV), &head, options);
    model.rootFrames[w] = d.rootFrame;
    model.axisPieces += d.axisPieces;
    for (std::uint32_t j = 0; j < g.controlPointCount; ++j) {
      model.rest[g.firstControlPoint + j] = d.rest[j];
      model.masses[g.firstControlPoint + j] = {vec4(d.masses[j], 0.0f), vec4(d.masses[j], 0.0f)};
      sketchedDirections[w].push_back(vec3(d.rest[j].restDirection));
    }
  }

  // Pre-stress: settle the hairstyle under gravity alone, then move every target and rest direction
  // by the sag it showed, so that the equilibrium lands on the sketch. A few rounds converge.
  reference::DynamicsEnvironment environment{pushOut, {}};
  constexpr int kRounds = 6;
  const std::uint32_t settleFrames = static_cast<std::uint32_t>(std::ceil(physics.frameRate * 1.5f));
  for (int round = 0; round <= kRounds; ++round) {
    std::vector<gpu::MassGpu> state = model.masses;
    for (std::uint32_t f = 0; f < settleFrames; ++f)
      reference::dynamicsStep(layout, model.rest, model.rootFrames, model.params, model.sweeps, environment, state);
    float error = 0.0f;
    for (std::size_t i = 0; i < state.size(); ++i)
      error = std::max(error, glm::length(vec3(state[i].position) - vec3(model.masses[i].position)));
    model.equilibriumError = error;
    if (round == kRounds || error < 1e-5f) break;
    for (std::size_t w = 0; w < layout.wisps.size(); ++w) {
      const gpu::WispGpu& g = layout.wisps[w];
      const std::span<const gpu::MassGpu> settled(state.data() + g.firstControlPoint, g.controlPointCount);
      const std::vector<vec3> settledDirections = localDirections(settled, model.rootFrames[w]);
      for (std::uint32_t j = 1; j < g.controlPointCount; ++j) {
        gpu::MassRestGpu& r = model.rest[g.firstControlPoint + j];
        const vec3 sketched(model.masses[g.firstControlPoint + j].position);
        r.target = vec4(vec3(r.target) + (sketched - vec3(settled[j].position)), r.target.w);
        const vec3 corrected = vec3(r.restDirection) + (sketchedDirections[w][j] - settledDirections[j]);
        r.restDirection = vec4(glm::normalize(corrected), 0.0f);
      }
    }
  }
  return model;
}

} // namespace hs::compute
