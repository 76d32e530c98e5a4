// Building the physical model: the sketched skeletons decomposed into masses and pre-stressed so
// they rest as drawn. Every setting is first checked against its kParameterRanges entry, the range
// the scene reader enforces, so a scene that loads also builds, and one built in C++ fails the same.
#include "PhysicsModel.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>

#include "ParameterRanges.h"
#include "ScalpPatch.h"
#include "StrandDecomposition.h"

namespace hs::compute {

namespace {

using glm::vec3;
using glm::vec4;

std::string formatValue(float v) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0.0f ? "Infinity" : "-Infinity";
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

[[noreturn]] void refuse(const std::string& field, const ParameterRange& range, const std::string& got) {
  throw std::invalid_argument(field + ": expected " + range.text() + ", got " + got);
}

// A PhysicsDesc built in C++ (a test, the bench, the window) meets the rules a file does, in the
// reader's words; gravity's components are named like the reader's paths (physics.gravity[1]).
void check(const ParameterRange& range, float value) { checkParameter(range, value); }
void check(const ParameterRange& range, std::uint32_t value) {
  if (!range.contains(static_cast<double>(value))) refuse(std::string(range.field), range, std::to_string(value));
}
void check(const ParameterRange& range, vec3 value) {
  for (int i = 0; i < 3; ++i)
    if (!range.containsFloat(value[i]))
      refuse(std::string(range.field) + "[" + std::to_string(i) + "]", range, formatValue(value[i]));
}

void checkPhysics(const PhysicsDesc& p) {
  check(parameterRange("physics.gravity"), p.gravity);
  check(parameterRange("physics.frameRate"), p.frameRate);
  check(parameterRange("physics.subSteps"), p.subSteps);
  check(parameterRange("physics.lengthIterations"), p.lengthIterations);
  check(parameterRange("physics.damping"), p.damping);
  check(parameterRange("physics.rootStiffness"), p.rootStiffness);
  check(parameterRange("physics.bendStiffness"), p.bendStiffness);
  check(parameterRange("physics.shapeStiffness"), p.shapeStiffness);
  check(parameterRange("physics.collisionMargin"), p.collisionMargin);
  check(parameterRange("physics.friction"), p.friction);
}

} // namespace

void checkParameter(const ParameterRange& range, float value) {
  if (!range.containsFloat(value)) refuse(std::string(range.field), range, formatValue(value));
}

gpu::DynamicsParamsGpu dynamicsParams(const PhysicsDesc& p, std::uint32_t wispCount) {
  checkPhysics(p);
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
  PhysicsModel model;
  model.params = dynamicsParams(physics, layout.wispCount());
  model.params.useCollision = pushOut ? 1u : 0u;
  model.sweeps = physics.lengthIterations;
  model.rest.resize(layout.controlPoints.size());
  model.masses.resize(layout.controlPoints.size());
  model.rootFrames.resize(layout.wisps.size());

  DecompositionOptions options;
  options.headMargin = physics.collisionMargin;
  for (std::size_t w = 0; w < layout.wisps.size(); ++w) {
    const gpu::WispGpu& g = layout.wisps[w];
    Decomposition d = decomposeStrand(wisps[w].points, patch.normal(wisps[w].rootUV), &head, options);
    // Masses start where the collision leaves them (outside the sampled head by the margin), so the
    // first step does not push them and the rest state is exact; the detail vectors take up the
    // difference, so the control points are still where they were sketched.
    if (pushOut) {
      bool moved = false;
      for (std::size_t j = 1; j < d.masses.size(); ++j) {
        const vec3 outside = pushOut(d.masses[j]);
        moved = moved || outside != d.masses[j];
        d.masses[j] = outside;
      }
      if (moved) d.rest = restData(wisps[w].points, d.masses, d.rootFrame);
    }
    model.rootFrames[w] = d.rootFrame;
    model.axisPieces += d.axisPieces;
    for (std::uint32_t j = 0; j < g.controlPointCount; ++j) {
      model.rest[g.firstControlPoint + j] = d.rest[j];
      model.masses[g.firstControlPoint + j] = {vec4(d.masses[j], 0.0f), vec4(d.masses[j], 0.0f)};
    }
  }

  // Pre-stress: choose every rest direction so that the sketched chain is a static solution of the
  // step. With the parent at its sketched place, no velocity and u = sketched - parent, one step
  // moves the mass to s + delta (delta = g dt^2) and the bend pull takes it to
  // (1 - k)(s + delta) + k (parent + L dir). That point lies on the ray through s exactly when
  // k L dir = a u - (1 - k) delta with |dir| = 1, which fixes a; the shape pull toward s and the
  // length constraint then land it on s. So gravity holds the sketch instead of sagging it.
  const vec3 delta = vec3(model.params.gravity) * model.params.stepSeconds * model.params.stepSeconds;
  for (std::size_t w = 0; w < layout.wisps.size(); ++w) {
    const gpu::WispGpu& g = layout.wisps[w];
    std::vector<vec3> sketched;
    for (std::uint32_t j = 0; j < g.controlPointCount; ++j) sketched.emplace_back(model.masses[g.firstControlPoint + j].position);
    const gpu::FrameGpu& root = model.rootFrames[w];
    for (std::uint32_t j = 1; j < g.controlPointCount; ++j) {
      gpu::MassRestGpu& r = model.rest[g.firstControlPoint + j];
      const float k = j == 1 ? model.params.rootStiffness : model.params.bendStiffness;
      const float length = r.target.w;
      if (k <= 0.0f || length <= 0.0f) continue;
      const vec3 u = sketched[j] - sketched[j - 1];
      const float ud = glm::dot(u, delta);
      const float m = 1.0f - k;
      const float discriminant = m * m * ud * ud - length * length * (m * m * glm::dot(delta, delta) - k * k * length * length);
      if (discriminant < 0.0f) continue; // too weak to hold against gravity: left to sag
      const float a = (m * ud + std::sqrt(discriminant)) / (length * length);
      const vec3 dir = glm::normalize(a * u - m * delta);
      r.restDirection = vec4(glm::dot(dir, vec3(root.tangent)), glm::dot(dir, vec3(root.normal)),
                             glm::dot(dir, vec3(root.binormal)), 0.0f);
    }
  }

  return model;
}

} // namespace hs::compute
