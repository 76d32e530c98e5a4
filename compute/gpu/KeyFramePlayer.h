// Key-frame playback on the GPU (§4.2): each frame the interpolation kernel moves every track's
// skeleton from one key toward the next; in the hybrid, the dynamics then simulate the skeletons
// pulled toward that path (gravity, GSFS strokes and head collision still act); then the
// formation passes rebuild the spiral roots (roots move in (u,v) between keys), imitators,
// fuzziness, render points and their collision. recordFrame() is the one place that orders those
// passes and their barriers. Everything the frames need is uploaded once.
#pragma once

#include <cstdint>
#include <memory>

#include <vulkan/vulkan.h>

#include "Buffer.h"
#include "GpuTimer.h"
#include "KeyFrameInterpolatePass.h"
#include "KeyFrameTimeline.h"
#include "PhysicsModel.h"

namespace hs::compute {

class ForceFieldPass;
struct HeadDistanceBuffers;
struct PreparedScene;
struct Scene;
class WispFormation;

// The hybrid's starting state: one mass per skeleton control point at rest, not moving, fixed root
// frames (the world axes: rest directions are re-expressed in them every frame), and the scene's
// physics settings with the shape pull toward the key-frame path set by physicsWeight w: per
// sub-step, shapeStiffness^w (at least 0.001^w), so 1 at w = 0 (the path itself) and the scene's
// shapeStiffness at w = 1. Throws
// std::invalid_argument naming the setting for an out-of-range physics parameter.
PhysicsModel buildHybridModel(const HairLayout& layout, const PhysicsDesc& physics, float physicsWeight);

class KeyFramePlayer {
public:
  static constexpr std::uint32_t kPassCount = 5; // key frames, key targets, force field, dynamics, reconstruct

  // `prepared` must hold a key-frame timeline (prepareScene of a scene with keyFrames), else
  // std::invalid_argument. Everything given must outlive the player.
  KeyFramePlayer(const engine::Context& context, const PreparedScene& prepared, const Scene& scene,
                 const WispFormation& formation, const HeadDistanceBuffers& head);
  ~KeyFramePlayer();

  // Records timeline frame `frame` (time = frame / frameRate; any order, except that the hybrid
  // simulates, so it expects frames in order from 0): "key frames", in the hybrid "key targets",
  // "force field", "dynamics" and "reconstruct", then every formation pass, with a timestamp
  // after each when `timer` is given.
  void recordFrame(VkCommandBuffer cmd, engine::GpuTimer* timer, std::uint64_t frame) const;

  const KeyFrameTimeline& timeline() const { return mTimeline; }
  bool hybrid() const { return mHybrid != nullptr; }
  // The hybrid's GSFS field pass (its buffers hold the last recorded frame's field); null without
  // the hybrid.
  const ForceFieldPass* field() const;
  float frameSeconds() const { return mFrameSeconds; }

private:
  struct Hybrid;

  const WispFormation& mFormation;
  const KeyFrameTimeline& mTimeline;
  float mFrameSeconds;
  engine::Buffer mTransitions;
  engine::Buffer mKeyNodes;
  KeyFrameInterpolatePass mInterpolate;
  std::unique_ptr<Hybrid> mHybrid;
};

} // namespace hs::compute
