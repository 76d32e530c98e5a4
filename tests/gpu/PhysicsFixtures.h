// A small hairstyle for multi-frame physics tests, given as captured control points on the built-in
// head (no stroke capture involved): straight wisps draped from the sides and the back, and curled
// wisps whose control points lie on a helix. PhysicsRig runs the real GPU simulation of a prepared
// scene frame by frame, several frames per submit, and reads its state back.
#pragma once

#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "Barriers.h"
#include "Buffer.h"
#include "Context.h"
#include "ForceField.h"
#include "Head.h"
#include "Frame.h"
#include "HeadDistanceBuffers.h"
#include "PreparedScene.h"
#include "ScalpPatch.h"
#include "Scene.h"
#include "Simulation.h"
#include "WispFormation.h"

namespace hs::test {

inline constexpr float kTwoPi = 6.28318530718f;

// A helix curl: kHelixPoints control points after the root, kHelixPointsPerTurn per turn.
inline constexpr std::uint32_t kHelixPointsPerTurn = 8;
inline constexpr std::uint32_t kHelixTurns = 3;
inline constexpr std::uint32_t kHelixPoints = kHelixPointsPerTurn * kHelixTurns + 1;
inline constexpr float kHelixRadius = 0.01f;
inline constexpr float kHelixPitch = 0.03f; // axial advance per turn

struct PhysicsWispPlan {
  glm::vec2 rootUV;
  bool helix;
};

// Sides and back of the head: the sides hang near the plane through the skull centre that faces
// the render camera, where a force stroke drawn across the head on screen blows.
inline std::vector<PhysicsWispPlan> physicsWispPlans() {
  return {{{0.04f, 0.40f}, false}, {{0.04f, 0.62f}, false}, {{0.10f, 0.52f}, true},
          {{0.96f, 0.42f}, false}, {{0.96f, 0.60f}, false}, {{0.90f, 0.50f}, true},
          {{0.30f, 0.85f}, false}, {{0.70f, 0.85f}, false}, {{0.50f, 0.95f}, true},
          {{0.18f, 0.70f}, false}};
}

// The plan's wisps on `head`: straight ones of 24 control points 1 cm apart hanging down and out,
// kept outside the head; curled ones a root followed by a helix (radius 1 cm, pitch 3 cm, 3 turns)
// around an axis that starts 2.5 cm out from the root and runs down and out.
inline compute::Scene makePhysicsScene(const compute::Head& head) {
  const compute::ScalpPatch patch = compute::ScalpPatch::fit(head);
  compute::Scene scene;
  scene.physics.enabled = true;
  for (const PhysicsWispPlan& plan : physicsWispPlans()) {
    compute::WispDesc wisp;
    wisp.rootUV = plan.rootUV;
    wisp.strandCount = 16;
    wisp.seed = static_cast<std::uint32_t>(scene.wisps.size()) + 1u;
    const glm::vec3 root = patch.position(plan.rootUV);
    const glm::vec3 normal = patch.normal(plan.rootUV);
    auto add = [&wisp](glm::vec3 p) {
      compute::CapturedPoint cp;
      cp.position = p;
      cp.closeness = 0.0008f;
      cp.fuzziness = 0.0f;
      wisp.controlPoints.push_back(cp);
    };
    add(root);
    if (plan.helix) {
      const glm::vec3 axis = glm::normalize(glm::vec3(0.0f, -1.0f, 0.0f) + 0.4f * normal);
      const glm::vec3 e1 = glm::normalize(normal - glm::dot(normal, axis) * axis);
      const glm::vec3 e2 = glm::cross(axis, e1);
      const glm::vec3 start = root + 0.025f * e1;
      for (std::uint32_t k = 0; k < kHelixPoints; ++k) {
        // Phase pi: the curl starts on the side of its axis that faces the root.
        const float t = kTwoPi * static_cast<float>(k) / static_cast<float>(kHelixPointsPerTurn) + 0.5f * kTwoPi;
        add(start + (kHelixPitch * static_cast<float>(k) / static_cast<float>(kHelixPointsPerTurn)) * axis +
            kHelixRadius * (std::cos(t) * e1 + std::sin(t) * e2));
      }
    } else {
      glm::vec3 p = root;
      for (std::uint32_t j = 1; j < 24; ++j) {
        const glm::vec3 dir = glm::normalize(glm::vec3(0.0f, -1.0f, 0.0f) + (j < 4 ? 1.0f : 0.3f) * normal);
        p = head.pushOutside(p + 0.01f * dir, 0.006f);
        add(p);
      }
    }
    scene.wisps.push_back(std::move(wisp));
  }
  return scene;
}

// A force stroke across the head on the scene's render camera, left to right on screen at the
// height of the wisps' middles: `duration` <= 0 is a steady wind.
inline compute::ForceStrokeDesc acrossTheHead(const compute::Scene& scene, const compute::Head& head, float strength,
                                              float duration) {
  compute::ForceStrokeDesc force;
  force.stroke.camera = scene.render.camera;
  const glm::vec3 center = head.skull().center;
  for (int i = 0; i <= 16; ++i) {
    const float x = -0.25f + 0.5f * static_cast<float>(i) / 16.0f;
    compute::StrokeSample sample;
    sample.screen = scene.render.camera.project(center + glm::vec3(x, -0.09f, 0.0f));
    sample.time = 0.01 * i;
    force.stroke.samples.push_back(sample);
  }
  force.strength = strength;
  force.startTime = 0.0f;
  force.duration = duration;
  return force;
}

// One simulated hairstyle on the GPU: the head's distance buffers and its frame (the formation and the simulation),
// fresh from a prepared scene (which must outlive the rig).
class PhysicsRig {
public:
  PhysicsRig(const engine::Context& context, compute::PreparedScene& prepared, const compute::Scene& scene)
      : mContext(context), mHead(context, *prepared.distance),
        mFrame3d(context, prepared, scene, compute::Frame::Motion::Physics, mHead, scene.physics.collisionMargin),
        mFormation(*mFrame3d.batches().front().formation), mSimulation(*mFrame3d.batches().front().simulation) {}

  // Records the next `frames` frames into one command buffer.
  void advance(std::uint32_t frames) {
    mContext.submitAndWait([&](VkCommandBuffer cmd) {
      for (std::uint32_t i = 0; i < frames; ++i) {
        if (mFrame > 0) engine::computeToCompute(cmd); // the previous frame's render points
        mFrame3d.record(cmd, nullptr, mFrame);
        ++mFrame;
      }
    });
  }

  std::uint32_t frame() const { return mFrame; } // frames recorded so far
  const compute::Simulation& simulation() const { return mSimulation; }
  std::vector<gpu::MassGpu> masses() const {
    return engine::readBufferAs<gpu::MassGpu>(mContext, mSimulation.buffers().masses);
  }
  std::vector<glm::vec4> renderPoints() const {
    return mFormation.buffers().readRenderPoints(mContext);
  }
  std::vector<gpu::ControlPointGpu> controlPoints() const {
    return engine::readBufferAs<gpu::ControlPointGpu>(mContext, mFormation.buffers().controlPoints);
  }

private:
  const engine::Context& mContext;
  compute::HeadDistanceBuffers mHead;
  compute::Frame mFrame3d; // one batch: the test hairstyles fit one binding
  const compute::WispFormation& mFormation;
  const compute::Simulation& mSimulation;
  std::uint32_t mFrame = 0;
};

} // namespace hs::test
