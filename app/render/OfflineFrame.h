// Headless frames of a prepared scene: every pass of a frame — the simulation when animating, the
// formation passes, the render — recorded into one command buffer in order with the barriers
// between them and a GPU timestamp after each pass, then submitted once. Pictures and strands are
// read back only after the frame has finished.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "CyHairFile.h"
#include "FieldArrowRenderer.h"
#include "GpuTimer.h"
#include "HairRenderer.h"
#include "HeadDistanceBuffers.h"
#include "KeyFramePlayer.h"
#include "PreparedScene.h"
#include "Simulation.h"
#include "WispFormation.h"

namespace hs::app {

// The picture an OfflineFrame draws.
struct PictureOptions {
  glm::uvec2 size{0};
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_8_BIT; // per pixel
  // The simulation's GSFS field drawn as arrows over every frame (FieldArrowRenderer); needs
  // `animate` and a scene without key frames.
  bool showField = false;
  // Each picture kept as the background recordLiveOver() draws the live hair on (the window).
  bool keepBackground = false;
};

class OfflineFrame {
public:
  // Without a picture, no renderer is created (export needs only the strands). With `animate`, a
  // scene with key frames gets a KeyFramePlayer (key frames, or the hybrid with physics), any
  // other a Simulation built from the scene's physics settings and force strokes. Throws
  // std::invalid_argument for `showField` without animated physics.
  OfflineFrame(const engine::Context& context, const compute::PreparedScene& prepared, const compute::Scene& scene,
               std::optional<PictureOptions> picture, bool animate);

  // More compute passes of the same frame, recorded after the hair's and before the render (the
  // wisp growing under the pen); they may mark one timestamp of their own.
  using ExtraPasses = std::function<void(VkCommandBuffer, engine::GpuTimer*)>;

  // The hairstyle at rest: forms the hair and, if there is a renderer, draws it.
  std::vector<engine::PassTime> run(const compute::Camera& camera, const RenderStyle& style);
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

  // How far render points are pushed out of the head (the same for any hair drawn with the scene).
  static float renderCollisionMargin(const compute::PreparedScene& prepared);

  std::vector<std::uint8_t> readPixels() const;
  compute::StrandSet readStrands() const;
  // Every strand's control points (the formation's strand points, before spline expansion and head
  // collision), thickness = width at each point.
  compute::StrandSet readControlPoints() const;
  const compute::WispFormation& formation() const { return mFormation; }
  const compute::Simulation* simulation() const { return mSimulation ? &*mSimulation : nullptr; }
  const compute::KeyFramePlayer* player() const { return mPlayer ? &*mPlayer : nullptr; }
  // Seconds between animation frames (needs `animate`).
  float frameSeconds() const;
  const HairRenderer* renderer() const { return mRenderer ? &*mRenderer : nullptr; }
  HairRenderer* renderer() { return mRenderer ? &*mRenderer : nullptr; }

private:
  void record(VkCommandBuffer cmd, const std::function<void(VkCommandBuffer)>& passes, const ExtraPasses& extra,
              const compute::Camera& camera, const RenderStyle& style);
  std::function<void(VkCommandBuffer)> animationPasses(std::uint32_t frame);

  const engine::Context& mContext;
  const compute::PreparedScene& mScene;
  compute::HeadDistanceBuffers mHeadDistance;
  compute::WispFormation mFormation;
  std::optional<compute::Simulation> mSimulation;
  std::optional<compute::KeyFramePlayer> mPlayer;
  std::optional<HairRenderer> mRenderer;
  std::optional<FieldArrowRenderer> mFieldArrows; // binds the renderer's camera and the simulation's field
  engine::GpuTimer mTimer;
};

} // namespace hs::app
