// One frame of a prepared hairstyle on the GPU, and the one function that records it. The hair is
// cut into batches of whole wisps that each fit one storage binding (HairSlices.h; one batch when
// the whole hairstyle fits), and every batch gets its own buffers and passes: the formation, and for
// an animated scene the physics (Simulation) or the key-frame player (with the hybrid's passes).
// record() orders every pass of every batch and places every barrier, top to bottom; passes()
// lists the passes it records, from the table in Passes.h, which sizes the GpuTimer.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <vulkan/vulkan.h>

#include "HairSlices.h"
#include "Passes.h"
#include "PreparedScene.h"

namespace hs::engine {
class Context;
class GpuTimer;
} // namespace hs::engine

namespace hs::compute {

struct HeadDistanceBuffers;
class KeyFramePlayer;
class Simulation;
class WispFormation;

class Frame {
public:
  // What moves the hair from frame to frame: nothing (the hairstyle at rest), the physics of the
  // scene's settings and force strokes, or the scene's key-frame timeline (with the hybrid's
  // physics when its physicsWeight is above 0).
  enum class Motion { Rest, Physics, KeyFrames };

  struct Batch {
    WispRange wisps;             // of the prepared scene
    const PreparedScene* scene;  // its hair: the prepared scene itself, or `slice`
    std::unique_ptr<PreparedScene> slice; // its own wisps and layout when the hair was split (no head)
    std::unique_ptr<WispFormation> formation;
    std::unique_ptr<Simulation> simulation;
    std::unique_ptr<KeyFramePlayer> player;
  };

  // `head` (the distance grid on the device) and `prepared` must outlive the frame; the prepared
  // head is lent to each batch while it is built and given back. `maxBindingBytes` 0: the device's
  // maxStorageBufferRange. In physics with scene.physics.fullStrands every batch is expanded to one
  // wisp per strand after the split (expandToFullStrands). Render points are pushed `renderMargin`
  // out of the head. Throws std::invalid_argument for KeyFrames without a timeline, for a wisp
  // that does not fit one binding on its own, and for hair whose estimated device memory
  // (estimateDeviceBytes) passes the device's heap, before anything is allocated.
  Frame(const engine::Context& context, PreparedScene& prepared, const Scene& scene, Motion motion,
        const HeadDistanceBuffers& head, float renderMargin, std::uint64_t maxBindingBytes = 0);
  ~Frame();
  Frame(const Frame&) = delete;
  Frame& operator=(const Frame&) = delete;

  // Device bytes the hair of `layout` will take, before anything is allocated: render points,
  // strand points and their rest lengths, strands, roots, control points, frames and masses (every
  // strand's, with `fullStrands`). The buffers of a few kilobytes and the head are left out.
  static std::uint64_t estimateDeviceBytes(const HairLayout& layout, bool fullStrands);

  // Records frame `frame` of every batch into `cmd` (animation frames in order from 0; at rest the
  // frame number is ignored), with a timestamp after each pass when `timer` is given. Ends with
  // every batch's render points written.
  void record(VkCommandBuffer cmd, engine::GpuTimer* timer, std::uint64_t frame) const;
  // Whether recording animation frame `frame` after `previous` would write the same hair again, so
  // that buffers holding `previous` need no pass for it. Only in key-frame playback without the
  // hybrid, where a frame is a function of its number: the same frame, or two frames on the held
  // end of the timeline (the last key, its drag noise faded out). Never at rest (the hairstyle
  // may have been edited in its buffers) nor in physics (each frame steps on from the last).
  bool holds(std::uint64_t frame, std::uint64_t previous) const;
  // The passes record() records for `frame`, in order, batch after batch.
  std::vector<Pass> passes(std::uint64_t frame) const;
  // Timestamps one frame takes at the most (begin() and a mark per pass), plus `extra`.
  std::uint32_t timerSlots(std::uint32_t extra = 0) const;

  Motion motion() const { return mMotion; }
  const std::vector<Batch>& batches() const { return mBatches; }
  // Forms only the strands a level of detail draws (WispFormation::setLevel), in every batch.
  void setLevel(float level) const;
  // Seconds between animation frames.
  float frameSeconds() const { return mFrameSeconds; }
  // The timeline time of animation frame `frame`.
  float secondsAt(std::uint64_t frame) const;
  // The key-frame timeline of the whole hairstyle (null unless Motion::KeyFrames).
  const KeyFrameTimeline* timeline() const { return mTimeline; }
  bool hybrid() const;
  std::uint64_t strandCount() const;
  std::uint64_t renderPointCount() const;
  std::uint64_t massCount() const;
  // Bytes of device memory held by every batch's buffers.
  std::uint64_t deviceBytes() const;

private:
  Motion mMotion;
  float mFrameSeconds;
  const KeyFrameTimeline* mTimeline = nullptr;
  std::vector<Batch> mBatches;
};

} // namespace hs::compute
