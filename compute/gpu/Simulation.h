// Physically based animation of a prepared hairstyle (§4.1): each frame the GSFS field is splatted
// for the frame's time, the skeletons' masses take all sub-steps of the frame, the skeleton control
// points are rebuilt from masses and detail vectors, and the formation passes rebuild every
// imitator, its fuzziness, its render points and their collision with the head from them, all on
// the GPU. recordFrame() is the one place that orders those passes and their barriers.
#pragma once

#include <vector>

#include <vulkan/vulkan.h>

#include "DynamicsBuffers.h"
#include "DynamicsPass.h"
#include "ForceFieldPass.h"
#include "GpuTimer.h"
#include "PhysicsModel.h"
#include "ReconstructPass.h"

namespace hs::compute {

class HeadDistanceField;
struct HeadDistanceBuffers;
struct PreparedScene;
struct Scene;
class WispFormation;

class Simulation {
public:
  static constexpr std::uint32_t kPassCount = 4; // roots, field, dynamics, reconstruct + followers

  Simulation(const engine::Context& context, const PreparedScene& prepared, const Scene& scene,
             const WispFormation& formation, const HeadDistanceField& field, const HeadDistanceBuffers& head);

  // Records frame `frame` (time = frame / frameRate; frames are recorded in order from 0): on frame
  // 0 the spiral roots, then "force field", "dynamics", "reconstruct" and the formation's
  // followers, with a timestamp after each pass when `timer` is given.
  void recordFrame(VkCommandBuffer cmd, engine::GpuTimer* timer, std::uint32_t frame) const;

  const PhysicsModel& model() const { return mModel; }
  // The simulation state on the device (masses, rest data), for tests and tools to read back.
  const DynamicsBuffers& buffers() const { return mBuffers; }
  // The GSFS field pass; its buffers().forces hold the field of the last recorded frame.
  const ForceFieldPass& field() const { return mField; }
  float frameSeconds() const { return mFrameSeconds; }

private:
  const WispFormation& mFormation;
  PhysicsModel mModel;
  float mFrameSeconds;
  DynamicsBuffers mBuffers;
  ForceFieldPass mField;
  DynamicsPass mDynamics;
  ReconstructPass mReconstruct;
};

} // namespace hs::compute
