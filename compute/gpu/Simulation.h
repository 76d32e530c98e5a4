// Physically based animation of a prepared hairstyle (§4.1): each frame the GSFS field is splatted
// for the frame's time, the skeletons' masses take all sub-steps of the frame, the skeleton control
// points are rebuilt from masses and detail vectors, and the formation passes rebuild every
// imitator, its fuzziness, its render points and their collision with the head from them, all on
// the GPU. This object holds the state and the passes; Frame::record() orders them.
#pragma once

#include <vector>

#include <vulkan/vulkan.h>

#include "DynamicsBuffers.h"
#include "DynamicsPass.h"
#include "ForceFieldPass.h"
#include "PhysicsModel.h"

namespace hs::compute {

class HeadDistanceField;
struct HeadDistanceBuffers;
struct PreparedScene;
struct Scene;
class WispFormation;

class Simulation {
public:
  Simulation(const engine::Context& context, const PreparedScene& prepared, const Scene& scene,
             const WispFormation& formation, const HeadDistanceField& field, const HeadDistanceBuffers& head);

  // The passes of a physics frame, in the order Frame::record() records them: the GSFS field at the
  // frame's time, every sub-step of the masses, the skeletons from masses and detail vectors.
  const ForceFieldPass& field() const { return mField; }
  const DynamicsPass& dynamics() const { return mDynamics; }

  const PhysicsModel& model() const { return mModel; }
  // The simulation state on the device (masses, rest data), for tests and tools to read back.
  const DynamicsBuffers& buffers() const { return mBuffers; }
  // The field's buffers().forces hold the field of the last recorded frame.
  float frameSeconds() const { return mFrameSeconds; }

private:
  PhysicsModel mModel;
  float mFrameSeconds;
  DynamicsBuffers mBuffers;
  ForceFieldPass mField;
  DynamicsPass mDynamics;
};

} // namespace hs::compute
