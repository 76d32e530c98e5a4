// The physical model of a hairstyle, built once when physics starts: every skeleton decomposed
// into masses and detail vectors (StrandDecomposition), the simulation parameters from the scene,
// and a rest shape pre-stressed so the sketched hairstyle is already in equilibrium under gravity:
// pressing play shows no sag and no jump (the paper is silent on this; hair tools are asked for it).
#pragma once

#include <functional>
#include <vector>

#include <glm/glm.hpp>

#include "HairLayout.h"
#include "ParameterRanges.h"
#include "Scene.h"
#include "StrokeCapture.h"
#include "hair_shared.h"

namespace hs::compute {

class Head;
class ScalpPatch;

struct PhysicsModel {
  std::vector<gpu::MassRestGpu> rest;    // per skeleton control point
  std::vector<gpu::MassGpu> masses;      // initial state: at rest, not moving
  std::vector<gpu::FrameGpu> rootFrames; // per wisp, fixed to the head
  gpu::DynamicsParamsGpu params{};
  std::uint32_t sweeps = 1;
  std::size_t axisPieces = 0;       // axis pieces over all wisps (more than wisps: some axes were split)
};

// Throws std::invalid_argument for a setting outside its kParameterRanges entry (ParameterRanges.h),
// in the scene reader's words: "physics.bendStiffness: expected a number in [0.5,1], got 0.3".
// `pushOut` moves a point out of the head (used by the pre-stress solve; may be empty).
PhysicsModel buildPhysicsModel(const HairLayout& layout, const std::vector<CapturedWisp>& wisps,
                               const ScalpPatch& patch, const Head& head, const PhysicsDesc& physics,
                               const std::function<glm::vec3(glm::vec3)>& pushOut);

// Throws std::invalid_argument as buildPhysicsModel does.
gpu::DynamicsParamsGpu dynamicsParams(const PhysicsDesc& physics, std::uint32_t wispCount);

// Throws std::invalid_argument "FIELD: expected WHAT, got VALUE" for a value outside the entry,
// compared as the scene reader stores it (a float against the bounds as floats), for the settings
// other models are built from (keyFrames.physicsWeight for the hybrid).
void checkParameter(const ParameterRange& range, float value);

} // namespace hs::compute
