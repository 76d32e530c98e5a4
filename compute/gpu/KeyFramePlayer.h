// Key-frame playback on the GPU (§4.2): each frame the interpolation kernel moves every track's
// skeleton from one key toward the next; in the hybrid, the dynamics then simulate the skeletons
// pulled toward that path (gravity, GSFS strokes and head collision still act); then the
// formation rebuilds the skeleton frames (the hybrid's dynamics write them), the roots (they move
// in (u,v) between keys), imitators, fuzziness, render points and their collision. This object holds the timeline's buffers and the
// passes; Frame::record() orders them. Everything the frames need is uploaded once.
#pragma once

#include <cstdint>
#include <memory>

#include <vulkan/vulkan.h>

#include "Buffer.h"
#include "DynamicsBuffers.h"
#include "DynamicsPass.h"
#include "ForceFieldPass.h"
#include "KeyFrameInterpolatePass.h"
#include "KeyFrameTimeline.h"
#include "PhysicsModel.h"

namespace hs::compute {

struct HeadDistanceBuffers;
struct PreparedScene;
struct Scene;
class WispFormation;

// The hybrid's starting state: one mass per skeleton control point at rest, not moving, fixed root
// frames (the world axes: rest directions are re-expressed in them every frame), and the scene's
// physics settings with the shape pull toward the key-frame path set by physicsWeight w: per
// sub-step, shapeStiffness^w (at least 0.001^w), so 1 at w = 0 (the path itself) and the scene's
// shapeStiffness at w = 1. Throws std::invalid_argument for a setting outside its kParameterRanges
// entry, in the scene reader's words (as buildPhysicsModel does; physicsWeight is
// keyFrames.physicsWeight).
PhysicsModel buildHybridModel(const HairLayout& layout, const PhysicsDesc& physics, float physicsWeight);

class KeyFramePlayer {
public:
  // `prepared` must hold a key-frame timeline (prepareScene of a scene with keyFrames), else
  // std::invalid_argument. Everything given must outlive the player.
  // `firstTrack`: the index of the prepared scene's first track in the whole hairstyle, when it is
  // a batch of it.
  KeyFramePlayer(const engine::Context& context, const PreparedScene& prepared, const Scene& scene,
                 const WispFormation& formation, const HeadDistanceBuffers& head, std::uint32_t firstTrack = 0);
  ~KeyFramePlayer();

  // The hybrid's passes over the same buffers, in the order Frame::record() records them after the
  // interpolation (which also writes the path as the masses' rest state): the GSFS field at the
  // frame's time, then dynamics (with the control points rebuilt) as in a physics frame.
  struct Hybrid {
    Hybrid(const engine::Context& context, const PreparedScene& prepared, const Scene& scene,
           const WispFormation& formation, const HeadDistanceBuffers& head);
    PhysicsModel model;
    DynamicsBuffers buffers;
    ForceFieldPass field;
    DynamicsPass dynamics;
  };

  // Skeletons and roots on the key-frame path, and in the hybrid the masses' rest state (record
  // with timeline().at(frame)).
  const KeyFrameInterpolatePass& interpolate() const { return mInterpolate; }
  // The hybrid's passes; null for pure key frames.
  const Hybrid* hybridPasses() const { return mHybrid.get(); }

  const KeyFrameTimeline& timeline() const { return mTimeline; }
  bool hybrid() const { return mHybrid != nullptr; }
  // The hybrid's GSFS field pass (its buffers hold the last recorded frame's field); null without
  // the hybrid.
  const ForceFieldPass* field() const;
  float frameSeconds() const { return mFrameSeconds; }

private:
  const KeyFrameTimeline& mTimeline;
  float mFrameSeconds;
  engine::Buffer mTransitions;
  engine::Buffer mKeyNodes;
  std::unique_ptr<Hybrid> mHybrid; // before mInterpolate, which writes the hybrid's rest state
  KeyFrameInterpolatePass mInterpolate;
};

} // namespace hs::compute
