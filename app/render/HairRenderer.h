// Draws the head and every strand into an offscreen target, straight from the formation's device
// buffers (no readback of strand data). record() only records; the caller orders it after the
// formation passes with a compute-to-render barrier (engine::computeToRender).
#pragma once

#include <cstdint>
#include <array>
#include <functional>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>
#include <vulkan/vulkan.h>

#include "Buffer.h"
#include "Camera.h"
#include "CompensationCurve.h"
#include "ComputeStrands.h"
#include "ComputePipeline.h"
#include "DescriptorSet.h"
#include "GraphicsPipeline.h"
#include "Image.h"
#include "LineDetail.h"
#include "LineStrips.h"
#include "Mesh.h"
#include "Occluder.h"
#include "Presenter.h"
#include "StrandLevels.h"
#include "StrandWidths.h"

namespace hs::compute {
struct HairBuffers;
struct HairLayout;
struct Scene;
} // namespace hs::compute

namespace hs::app {

struct RenderStyle {
  glm::vec3 rootColor{0.16f, 0.09f, 0.05f};
  glm::vec3 tipColor{0.38f, 0.24f, 0.13f};
  glm::vec3 skinColor{0.86f, 0.68f, 0.56f};
  glm::vec3 background{0.80f, 0.83f, 0.88f};
  glm::vec3 lightDirection{0.45f, 0.75f, 0.5f}; // toward the light
  float opacity = 0.85f;
};

// The renderer's colours from the scene's render settings.
RenderStyle styleOf(const compute::Scene& scene);

class HairRenderer;

// How strands are drawn (`--strand-primitive`). Ribbon: two triangles per render segment, a
// camera-facing strip of the strand's width (at least a pixel), pulled from storage buffers.
// Line: one-pixel lines, an indexed line strip per batch, the render points read as vertex
// attributes. Compute: a compute shader splats every render segment into per-pixel sums
// (strand_raster.comp), composited over the head; always one sample per pixel. A strand narrower
// than a pixel keeps its coverage as alpha in all three.
enum class StrandPrimitive { Ribbon, Line, Compute };
inline constexpr StrandPrimitive kStrandPrimitives[] = {StrandPrimitive::Ribbon, StrandPrimitive::Line,
                                                        StrandPrimitive::Compute};
std::string_view primitiveName(StrandPrimitive primitive);
// nullopt for a name that is none of them.
std::optional<StrandPrimitive> parseStrandPrimitive(std::string_view name);
// The fastest primitive on this kind of device at equal picture quality (docs/performance.md).
StrandPrimitive defaultStrandPrimitive(const engine::Context& context);
// "line strands, 1 sample per pixel": how a renderer draws.
std::string pictureDescription(const HairRenderer& renderer);
// Samples per pixel when none is asked for: 1 on a CPU device (the hair's coverage alpha smooths
// it; more samples multiply the fragment work there), 8 (or the device's most) on a GPU.
VkSampleCountFlagBits defaultSamples(const engine::Context& context);

// One batch of hair to draw: its layout, the buffers its render points were formed in, and the
// index its first strand has in the whole hairstyle.
struct HairSource {
  const compute::HairLayout* layout;
  const compute::HairBuffers* buffers;
  std::uint32_t firstStrand = 0;
};

class HairRenderer {
public:
  // The head is drawn from its mesh simplified to this many triangles (Mesh::simplified), with
  // back faces culled: on a CPU device its triangles cost as much as the hair's, and the distance
  // grid, not the drawn mesh, keeps the hair out of the head.
  static constexpr std::size_t kMaxHeadTriangles = 10000;

  // Draws every batch of `hair` (one descriptor set each; they must outlive the renderer).
  // `samples` per pixel (the device's largest supported count up to it). With `keepBackground`,
  // every record() keeps the head and the hairstyle as the background recordLiveOver() draws on.
  HairRenderer(const engine::Context& context, const compute::Mesh& head, std::span<const HairSource> hair,
               std::uint32_t width, std::uint32_t height, VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_8_BIT,
               bool keepBackground = false, StrandPrimitive primitive = StrandPrimitive::Ribbon);
  // One batch.
  HairRenderer(const engine::Context& context, const compute::Mesh& head, const compute::HairLayout& layout,
               const compute::HairBuffers& hair, std::uint32_t width, std::uint32_t height,
               VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_8_BIT, bool keepBackground = false,
               StrandPrimitive primitive = StrandPrimitive::Ribbon)
      : HairRenderer(context, head, std::span<const HairSource>(std::array{HairSource{&layout, &hair}}), width,
                     height, samples, keepBackground, primitive) {}

  // Updates the camera and shading uniforms (host writes: call before recording, not while a
  // previous frame using them is in flight) and records the draw. `overlay`, when given, records
  // more draws into the same rendering scope after the hair (debug views such as
  // FieldArrowRenderer), with the target's viewport and depth and cameraBuffer() already current.
  // `stripsDone`, when given, is recorded after the line strips are rewritten and before the draw
  // (a timestamp: the strips' own pass); lines only.
  void record(VkCommandBuffer cmd, const compute::Camera& camera, const RenderStyle& style,
              const std::function<void(VkCommandBuffer)>& overlay = {},
              const std::function<void(VkCommandBuffer)>& stripsDone = {});
  // Ribbons at full density, a part at a time: draws the head and wisps [first, end) of the whole
  // hairstyle (counted over every batch in order) over a cleared picture when `first` is 0, and
  // wisps [first, end) over the picture the part before left otherwise. Parts that follow each other
  // from 0 to wispCount() draw what record() draws, each in a submission of its own if need be
  // (a long picture split over a window's frames). Throws std::logic_error for another primitive,
  // a level below 1, live hair or a kept background.
  void recordWisps(VkCommandBuffer cmd, const compute::Camera& camera, const RenderStyle& style, std::size_t first,
                   std::size_t end);
  // Ribbons: the wisps over every batch, and the render points of wisp `wisp`.
  std::size_t wispCount() const;
  std::uint64_t wispRenderPoints(std::size_t wisp) const;
  // Draws the live hair alone over the background the last record() kept (same camera: the
  // hairstyle and the view have not changed since), so a stroke being drawn costs its own wisp's
  // draw, not the whole head of hair's. Needs `keepBackground` and a record() before.
  void recordLiveOver(VkCommandBuffer cmd, const std::function<void(VkCommandBuffer)>& stripsDone = {});
  // Whether a picture rewrites line strips before it draws (lines): the pass `stripsDone` follows.
  bool rewritesLineStrips() const { return mLineIndexPipeline.has_value(); }
  bool hasBackground() const { return mTarget.hasBackground(); }
  // Whether record() keeps its picture as the background (a renderer made with `keepBackground`
  // keeps it unless told not to: an animation, whose every picture is new, need not copy it aside).
  // Not keeping it leaves no background until a record() keeps one again.
  // Pictures below full density drawn at half the width and height, shown so and read back scaled
  // up (linear filtering): a quarter of the pixels to fill where wide strands fill many (the
  // window's frame budget). Only at the levels a measured compensation says (CompensationCurve::
  // reducedAt), or every level while the width is forced (setStrandPixels); not for compute
  // strands, nor while a background is kept.
  void setReducedBelowFull(bool reduced);
  bool reducedBelowFull() const { return mReduced.has_value(); }
  void setKeepBackground(bool keep);
  bool keepsBackground() const { return mKeepBackground; }
  // Draws a second hairstyle after this one (the wisp growing under the pen, LiveWisp), with the
  // instanced draws of `layout`: in the same pass, or with `keepBackground` in a pass of its own
  // over the kept picture. nullptr draws no more. `hair` must stay alive until the next call. Not
  // while a frame drawing the previous one is in flight.
  void setLiveHair(const compute::HairBuffers* hair, const compute::HairLayout* layout);
  // The last picture at the renderer's size (one drawn reduced, scaled up first; waits).
  std::vector<std::uint8_t> readPixels() const;
  // The image the last record() drew, to show: the picture, or the reduced one (setReducedBelowFull),
  // in COLOR_ATTACHMENT_OPTIMAL.
  engine::Presenter::Picture shownPicture() const;
  std::uint32_t width() const { return mTarget.width(); }
  std::uint32_t height() const { return mTarget.height(); }
  VkSampleCountFlagBits samples() const { return mTarget.samples(); }
  StrandPrimitive primitive() const { return mPrimitive; }
  // The strand level of detail the next record() draws (compute::StrandLevels): the fraction of
  // every wisp's strands, in (0, 1], each drawn wider by the density compensation so that the
  // hair's coverage stays close to the whole hairstyle's. The live hair is always drawn whole.
  void setLevel(float level);
  float level() const { return mLevel; }
  // The density compensation measured for this hairstyle (DensityCalibration; none, or a curve of
  // no levels: a pixel for each strand a strand stands for, up to 4). Throws std::invalid_argument for a curve whose levels and
  // widths do not pair up or whose levels do not rise.
  void setCompensation(std::optional<CompensationCurve> curve) { mWidths.setCompensation(std::move(curve)); }
  const std::optional<CompensationCurve>& compensation() const { return mWidths.compensation(); }
  // Every strand drawn `pixels` wide below full density whatever the level (for the calibration's
  // trials; none: the compensation). Throws std::invalid_argument below 1 pixel.
  void setStrandPixels(std::optional<float> pixels) { mWidths.setForced(pixels); }
  // The widest a strand is drawn, pixels; the last record()'s pixels of the whole picture per
  // scene unit at the distance of the camera's target, and the size it drew at against the whole
  // picture's (1, or about 1/2 drawn reduced).
  float maxStrandPixels() const { return mWidths.maxPixels(); }
  float pixelsPerUnit() const { return mPicturePixelsPerUnit; }
  float drawnScale() const { return mPicturePixelsPerUnit > 0.0f ? mPixelsPerUnit / mPicturePixelsPerUnit : 1.0f; }
  // Lines: how far, in pixels, a render point left out may lie from the strip drawn instead
  // (LineDetail.h; kLineTolerancePixels by default); 0 draws every render point.
  void setLineTolerance(float pixels);
  float lineTolerance() const { return mLineTolerance; }
  // Lines: whether the strips leave out the segments at their ends that the head hides (LineDetail.h:
  // the head's convex stand-in, found inside the drawn mesh when it encloses a volume); on by
  // default. Off draws them to be hidden by the depth test, the same picture at a higher cost.
  void setLineOcclusion(bool on) { mLineOcclusion = on; }
  bool lineOcclusion() const { return mLineOcclusion; }
  // Lines: the head's convex stand-in, if its drawn mesh has one: fitted on first use (tens of
  // milliseconds for a head of 10k triangles), or taken from another line renderer drawing the
  // same head (shareHeadOccluder).
  const std::optional<compute::Ellipsoid>& headOccluder() const;
  void shareHeadOccluder(const HairRenderer& drawingTheSameHead);
  // Lines: the occluder the last record() left batch `batch`'s strips to (hides nothing with the
  // occlusion off).
  LineOccluder lineOccluder(std::size_t batch) const;
  // Lines: batch `batch`'s index buffer as the last record() wrote it: every strand's strip in the
  // layout's order, then in level order (waits for the device; for tests and studies).
  std::vector<std::uint32_t> readLineStrips(std::size_t batch) const;
  // Lines: the segments the last record() drew, over every batch (waits for the device).
  std::uint64_t lineSegments() const;
  std::uint64_t drawnStrands() const; // of the hairstyle at the level
  std::uint64_t strandCount() const;
  // The uniform CameraGpu that record() writes, for overlays to bind.
  const engine::Buffer& cameraBuffer() const { return mCamera; }

private:
  struct DrawnHead {
    compute::Mesh mesh;
  };
  HairRenderer(const engine::Context& context, const DrawnHead& drawn, std::span<const HairSource> hair,
               std::uint32_t width, std::uint32_t height, VkSampleCountFlagBits samples, bool keepBackground,
               StrandPrimitive primitive);

  const engine::Context& mContext;
  StrandPrimitive mPrimitive;
  engine::OffscreenTarget mTarget;
  std::optional<engine::OffscreenTarget> mReduced; // setReducedBelowFull
  bool mShownReduced = false;                      // the last record() drew into mReduced
  // One instanced draw per wisp: its strands all have the same number of render points.
  struct WispDraw {
    std::uint32_t vertexCount;
    std::uint32_t strandCount;
    std::uint32_t firstStrand;
  };
  // A batch of hair and what draws it. Ribbons: a descriptor set and a draw per wisp. Lines: one
  // indexed draw over the render points, with each point's LineAttributesGpu as attributes.
  // Compute: the rasterizer's descriptor set over the render points and the same attributes.
  struct HairSet {
    StrandPrimitive drawnAs;
    std::uint32_t firstStrand = 0;
    std::uint32_t renderPointCount = 0;
    const engine::Buffer* renderPoints = nullptr;
    const compute::StrandLevels* levels = nullptr; // the batch's (HairBuffers::levels)
    std::optional<engine::DescriptorSet> set;
    std::vector<WispDraw> draws;
    std::optional<engine::Buffer> strandOrder;     // ribbons: each wisp's strands by rank
    std::optional<LineStrips> lineStrips;          // lines
    std::optional<engine::Buffer> lineAttributes;
    std::uint32_t strandsPerWisp = 1; // the layout's mean (CompensationCurve::pixelsAt)
  };
  // A batch's strands at `level`: the pixels across them (StrandWidths::pixels, HairDrawPush::
  // minPixels) and the width its lines are drawn at (StrandWidths::linePixels).
  float compensationPixels(const HairSet& hair, float level) const;
  float linePixels(const HairSet& hair, float level) const;
  // The occluder of a batch's strips in the picture record() draws: from the last camera, for
  // lines `linePixels` wide.
  LineOccluder occluderFor(float linePixels) const;
  HairSet hairSet(const HairSource& source, StrandPrimitive drawnAs) const;
  // Lines: the strips for this picture's camera (line_indices.comp), before the draw: every
  // batch's with `hairstyle`, and the live hair's.
  // Then `stripsDone`, when given (record()'s timestamp of the strips' pass).
  void recordLineIndices(VkCommandBuffer cmd, bool hairstyle,
                         const std::function<void(VkCommandBuffer)>& stripsDone = {}) const;
  // Draws a ribbon or line set inside a rendering scope at `level` (the live hair: always 1);
  // ribbons: its wisps [firstWisp, endWisp) only.
  void recordHair(VkCommandBuffer cmd, const HairSet& hair, float level, std::size_t firstWisp = 0,
                  std::size_t endWisp = SIZE_MAX) const;
  // Writes the camera (for `target`'s size) and shading uniforms.
  void writeUniforms(const compute::Camera& camera, const RenderStyle& style, const engine::OffscreenTarget& target);
  // Draws the head inside a rendering scope.
  void recordHead(VkCommandBuffer cmd) const;
  // Compute strands: ends the scope the head was drawn in, splats every batch, and composites the
  // sums over the head in a scope that goes on with the same attachments.
  void recordComputeStrands(VkCommandBuffer cmd);
  std::uint32_t mHeadIndexCount;
  engine::Buffer mCamera;
  engine::Buffer mShading;
  engine::Buffer mHeadPositions;
  engine::Buffer mHeadNormals;
  engine::Buffer mHeadIndices;
  engine::GraphicsPipeline mHeadPipeline;
  engine::DescriptorSet mHeadSet;
  std::optional<engine::GraphicsPipeline> mRibbonPipeline;
  std::optional<engine::GraphicsPipeline> mLinePipeline; // lines, and the live hair of compute strands
  std::optional<engine::ComputePipeline> mLineIndexPipeline; // lines: line_indices.comp
  float mLineTolerance;
  bool mLineOcclusion = true;
  // Lines: inside the drawn head (Occluder.h), fitted on first use from mDrawnHead, then released.
  mutable std::optional<compute::Ellipsoid> mHeadOccluder;
  mutable std::optional<compute::Mesh> mDrawnHead;
  compute::Bounds mHeadBounds;
  glm::vec3 mEye{0.0f};          // the last record()'s
  float mFocalPixels = 0.0f;     // the last record()'s, as drawn
  std::optional<ComputeStrands> mComputeStrands; // compute strands: the rasterizer and its sums
  std::vector<HairSet> mHair;
  std::optional<HairSet> mLive;
  float mLevel = 1.0f;
  bool mKeepBackground;
  float mPixelsPerUnit = 0.0f;  // the last record()'s focal length over the eye's distance to its target, as drawn
  float mPicturePixelsPerUnit = 0.0f; // ... in the whole picture
  StrandWidths mWidths; // the density compensation's (the widest: the device's widest line, for lines)
};

} // namespace hs::app
