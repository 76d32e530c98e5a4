// Frames of a prepared scene with their picture: the hair's passes (compute::Frame: the physics or
// the key frames when animating, the formation, every batch of a hairstyle larger than one storage
// binding) and the render, recorded into one command buffer, then submitted once (or recorded into
// a window's command buffer); GPU timestamps around the frame, or after each pass when asked
// (setPassTimes). Pictures and strands are read back only after the frame has finished.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "CyHairFile.h"
#include "FieldArrowRenderer.h"
#include "Frame.h"
#include "GpuTimer.h"
#include "HairRenderer.h"
#include "HeadDistanceBuffers.h"
#include "PictureQuality.h"
#include "PreparedScene.h"

namespace hs::app {

// The picture an RenderedFrame draws.
struct PictureOptions {
  glm::uvec2 size{0};
  std::optional<VkSampleCountFlagBits> samples;  // per pixel; none: defaultSamples()
  std::optional<StrandPrimitive> primitive;      // none: defaultStrandPrimitive()
  // Strands drawn of the whole hairstyle (HairRenderer::setLevel); none: all.
  std::optional<std::uint64_t> lodStrands;
  // The simulation's GSFS field drawn as arrows over every frame (FieldArrowRenderer); needs
  // `animate` and a scene without key frames.
  bool showField = false;
  // Each picture kept as the background recordLiveOver() draws the live hair on (the window).
  bool keepBackground = false;
  // Lines: pixels a render point left out may lie from the strip drawn (HairRenderer::setLineTolerance).
  std::optional<float> lineTolerance;
  // Lines: whether the strips leave out the segments the head hides (HairRenderer::setLineOcclusion).
  bool lineOcclusion = true;
  // Pictures below full density drawn at half the size and scaled up (HairRenderer::setReducedBelowFull).
  bool reducedBelowFull = false;
};

// The pictures a picture's quality is measured against (PictureQuality): the bare head's and the
// ribbons' of all of `hair` as formed, `width` x `height` from `camera`. Waits.
struct ReferencePictures {
  std::vector<std::uint8_t> bare;
  std::vector<std::uint8_t> ribbons;
};
// The bare head's picture alone (waits).
std::vector<std::uint8_t> drawBarePicture(const engine::Context& context, const compute::Mesh& head,
                                          std::uint32_t width, std::uint32_t height, VkSampleCountFlagBits samples,
                                          const compute::Camera& camera, const RenderStyle& style);
ReferencePictures drawReferencePictures(const engine::Context& context, const compute::Mesh& head,
                                        std::span<const HairSource> hair, std::uint32_t width, std::uint32_t height,
                                        VkSampleCountFlagBits samples, const compute::Camera& camera,
                                        const RenderStyle& style);

class RenderedFrame {
public:
  // Without a picture, no renderer is created (export needs only the strands). With `animate`, a
  // scene with key frames plays them (key frames, or the hybrid with physics), any other simulates
  // its physics settings and force strokes. The hair is split into batches of at most
  // `maxBindingBytes` per storage binding (0: the device's limit). `prepared` must outlive the
  // frame (its head is lent to the batches while they are built). Throws std::invalid_argument
  // for `showField` without animated physics.
  RenderedFrame(const engine::Context& context, compute::PreparedScene& prepared, const compute::Scene& scene,
               std::optional<PictureOptions> picture, bool animate, std::uint64_t maxBindingBytes = 0);

  // More compute passes of the same frame, recorded after the hair's and before the render (the
  // wisp growing under the pen); they may mark one timestamp of their own.
  using ExtraPasses = std::function<void(VkCommandBuffer, engine::GpuTimer*)>;

  // The hairstyle at rest: forms the hair and, if there is a renderer, draws it.
  std::vector<engine::PassTime> run(const compute::Camera& camera, const RenderStyle& style);
  // Draws the hair the last frame formed, without forming it again (more views of a hairstyle no
  // one edits in between); the picture's passes alone. Waits.
  std::vector<engine::PassTime> redraw(const compute::Camera& camera, const RenderStyle& style);
  // Animation frame `frame` (0, 1, 2, ... in order): plays or simulates one frame, forms and draws
  // the hair.
  std::vector<engine::PassTime> runAnimationFrame(std::uint32_t frame, const compute::Camera& camera,
                                                  const RenderStyle& style);

  // The same frames recorded into the caller's command buffer, which submits them with more of its
  // own (a window records its present after them); passTimes() gives their GPU times once that
  // submission has finished. Host writes (the renderer's uniforms): one frame in flight.
  // recordRedraw() draws the hair the last frame formed, without forming it again (frames in which
  // only the camera or the extra passes changed).
  void recordRun(VkCommandBuffer cmd, const compute::Camera& camera, const RenderStyle& style,
                 const ExtraPasses& extra = {});
  void recordRedraw(VkCommandBuffer cmd, const compute::Camera& camera, const RenderStyle& style,
                    const ExtraPasses& extra = {});
  void recordAnimationFrame(VkCommandBuffer cmd, std::uint32_t frame, const compute::Camera& camera,
                            const RenderStyle& style, const ExtraPasses& extra = {});
  // The extra passes and the live hair drawn over the last picture kept (keepBackground; the
  // hairstyle and the camera as they were): the picture of a stroke being drawn.
  void recordLiveOver(VkCommandBuffer cmd, const ExtraPasses& extra);
  std::vector<engine::PassTime> passTimes() const { return mTimer.passTimes(); }
  // With pass times, a timestamp follows every pass and passTimes() gives each pass's time (bench,
  // the window's pass panel, --pass-times); without (the default), the frame records two
  // timestamps, and passTimes() gives one time, named kFrameTime: the GPU's time for the whole
  // frame. Takes effect from the next frame recorded.
  void setPassTimes(bool on) { mPassTimes = on; }
  static constexpr const char* kFrameTime = "frame";

  // How far render points are pushed out of the head (the same for any hair drawn with the scene).
  static float renderCollisionMargin(const compute::PreparedScene& prepared);

  std::vector<std::uint8_t> readPixels() const;
  compute::StrandSet readStrands() const;
  // Every strand's control points (the formation's strand points, before spline expansion and head
  // collision), thickness = width at each point.
  compute::StrandSet readControlPoints() const;
  // The hair's passes and buffers, batch by batch.
  const compute::Frame& frame() const { return mFrame; }
  // Seconds between animation frames (needs `animate`).
  float frameSeconds() const;
  const HairRenderer* renderer() const { return mRenderer ? &*mRenderer : nullptr; }
  // The passes the picture records, in order, each with its timestamp: the line strips (lines
  // only), then the render; none without a picture.
  std::vector<compute::Pass> picturePasses() const;
  // The strand level of detail the next frames draw (HairRenderer::setLevel) and, when animating,
  // form: a frame at rest forms every strand once, and later redraws draw them at any level.
  void setLevel(float level);
  // Forms every strand of the frame last recorded again (its skeletons as they are), whatever the
  // level: for a picture of the whole hairstyle after frames formed at a level. Waits.
  void formAllStrands();
  // The batches as a renderer draws them (another renderer may draw the same hair).
  std::vector<HairSource> hairSources() const;
  // The picture last drawn against the ribbons' picture of the same hair with every strand formed
  // and drawn, and the bare head's (PictureQuality), from `camera` at the picture's size; forms
  // every strand (formAllStrands). `prepared` is the scene the frame was made from.
  PictureQuality qualityAgainstRibbons(const compute::PreparedScene& prepared, const compute::Camera& camera,
                                       const RenderStyle& style);
  // The pictures that quality is measured against (drawReferencePictures) at the picture's size,
  // every strand formed first (formAllStrands).
  ReferencePictures referencePictures(const compute::PreparedScene& prepared, const compute::Camera& camera,
                                      const RenderStyle& style);
  const engine::Context& context() const { return mContext; }
  HairRenderer* renderer() { return mRenderer ? &*mRenderer : nullptr; }

private:
  // The hair's passes of `frame` (none: draw the hair already formed), the extra passes, the render.
  void record(VkCommandBuffer cmd, std::optional<std::uint64_t> frame, const ExtraPasses& extra,
              const compute::Camera& camera, const RenderStyle& style);
  // The timer the passes mark (none without pass times), the line strips' mark, the frame's last mark.
  engine::GpuTimer* passTimer();
  std::function<void(VkCommandBuffer)> stripsDone();
  void endTiming(VkCommandBuffer cmd);
  // Every strand of every batch, with the points of one of the formation's buffers.
  compute::StrandSet readPoints(bool render) const;

  const engine::Context& mContext;
  compute::HeadDistanceBuffers mHeadDistance;
  compute::Frame mFrame;
  std::optional<HairRenderer> mRenderer;
  std::optional<FieldArrowRenderer> mFieldArrows; // binds the renderer's camera and the simulation's field
  bool mFieldActs = false; // at the last animation frame recorded: else the field's buffer is not written
  // The animation frame whose hair the buffers hold: a frame that holds it (Frame::holds) records
  // no compute pass. Reset by a change of level.
  std::optional<std::uint64_t> mFormedFrame;
  float mLevel = 1.0f; // the level of detail last set
  engine::GpuTimer mTimer;
  bool mPassTimes = false;
};

} // namespace hs::app
