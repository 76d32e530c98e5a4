// Plain C++ of the dynamics kernel (dynamics.comp: the step, then the control points rebuilt),
// written independently of
// the GLSL in the same order of operations. Also the load-time solver that pre-stresses the rest
// shape, since it runs the same step.
#pragma once

#include <functional>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "HairLayout.h"
#include "hair_shared.h"

namespace hs::compute::reference {

struct DynamicsEnvironment {
  // Collision in a sub-step's first sweep: a point stepped toward outside the head (or unchanged),
  // and the head's distance linearized at the point sampled, d(x) ~ dot(tangent.xyz, x) + tangent.w
  // (the kernel's: HeadDistanceField::stepOutside).
  std::function<glm::vec3(glm::vec3, glm::vec4& tangent)> pushOut;
  std::function<glm::vec3(glm::vec3)> field;   // GSFS acceleration at a point
};

// One dispatch of dynamics.comp: params.subSteps sub-steps of every wisp.
void dynamicsStep(const HairLayout& layout, std::span<const gpu::MassRestGpu> rest,
                  std::span<const gpu::FrameGpu> rootFrames, const gpu::DynamicsParamsGpu& params,
                  std::uint32_t sweeps, const DynamicsEnvironment& environment, std::vector<gpu::MassGpu>& masses);

// The end of dynamics.comp: control point positions from masses and detail vectors.
void reconstruct(const HairLayout& layout, std::span<const gpu::MassRestGpu> rest,
                 std::span<const gpu::FrameGpu> rootFrames, std::span<const gpu::MassGpu> masses,
                 std::vector<gpu::ControlPointGpu>& controlPoints);

} // namespace hs::compute::reference
