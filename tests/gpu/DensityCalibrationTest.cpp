// The density compensation measured (measureCompensation): each level's width is the one whose
// coverage comes closest to the whole hairstyle's ribbons', and with the curve the renderer draws
// every level measured within the quality bound (coverage within 5 %); between them, the curve's
// widths follow the strands each wisp draws.
#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>

#include <gtest/gtest.h>

#include "DensityCalibration.h"
#include "GpuTest.h"
#include "Head.h"
#include "PhysicsFixtures.h"
#include "PictureQuality.h"
#include "PreparedScene.h"
#include "RenderedFrame.h"

namespace hs::test {
namespace {

constexpr glm::uvec2 kSize{320, 240};

class DensityCalibrationTest : public GpuTest {
protected:
  void SetUp() override {
    GpuTest::SetUp();
    mHead = compute::makeProceduralHead();
    // The physics fixture's wisps (straight and curled ones over the scalp), at rest, each of 128 strands.
    mScene = makePhysicsScene(*mHead);
    mScene.physics.enabled = false;
    for (compute::WispDesc& wisp : mScene.wisps) wisp.strandCount = 128;
    mScene.render.camera = compute::orbitCamera(mHead->skull().center, 0.6f, 20.0f, 25.0f, static_cast<int>(kSize.x),
                                                static_cast<int>(kSize.y));
    mPrepared.emplace(compute::prepareScene(mScene, "calibration test"));
  }

  // The hairstyle at rest, formed and drawn as lines at `size` (drawn reduced below full density
  // with `reduced`).
  std::unique_ptr<app::RenderedFrame> linesAtRest(glm::uvec2 size, bool reduced = false) {
    app::PictureOptions picture{size};
    picture.primitive = app::StrandPrimitive::Line;
    picture.reducedBelowFull = reduced;
    auto frame = std::make_unique<app::RenderedFrame>(context(), *mPrepared, mScene, picture, false);
    frame->run(mScene.render.camera, app::styleOf(mScene));
    return frame;
  }

  // The coverage error of `frame`'s picture at `level`, every strand `pixels` wide (none: the
  // renderer's compensation).
  double errorAt(app::RenderedFrame& frame, const app::ReferencePictures& reference, float level,
                 std::optional<float> pixels) {
    app::HairRenderer& renderer = *frame.renderer();
    renderer.setLevel(level);
    renderer.setStrandPixels(pixels);
    const app::RenderStyle style = app::styleOf(mScene);
    context().submitAndWait([&](VkCommandBuffer cmd) { frame.recordRedraw(cmd, mScene.render.camera, style); });
    renderer.setStrandPixels(std::nullopt);
    return app::comparePictures(reference.bare, reference.ribbons, frame.readPixels()).coverageError();
  }

  std::unique_ptr<compute::Head> mHead;
  compute::Scene mScene;
  std::optional<compute::PreparedScene> mPrepared;
};

TEST_F(DensityCalibrationTest, EachLevelsWidthIsTheClosestAndTheCurveHoldsTheBound) {
  const auto framed = linesAtRest(kSize);
  app::RenderedFrame& frame = *framed;
  const app::RenderStyle style = app::styleOf(mScene);
  const app::CompensationCurve curve = app::measureCompensation(frame, *mPrepared, mScene.render.camera, style);
  ASSERT_EQ(curve.levels.size(), app::kCompensationLevels.size());
  EXPECT_GT(curve.pixelsPerUnit, 0.0f);
  const auto reference = frame.referencePictures(*mPrepared, mScene.render.camera, style);
  ASSERT_GT(app::comparePictures(reference.bare, reference.ribbons, reference.ribbons).referenceCoverage, 0.01)
      << "the hair must be on screen";

  for (std::size_t i = 0; i < curve.levels.size(); ++i) {
    SCOPED_TRACE(curve.levels[i]);
    EXPECT_EQ(curve.levels[i], app::kCompensationLevels[i]);
    if (i > 0) {
      EXPECT_LE(curve.pixels[i], curve.pixels[i - 1]) << "a higher level needs no wider strands";
    }
    // No width beside it comes closer (the coverage grows with the width).
    const float w = curve.pixels[i];
    const double at = std::abs(errorAt(frame, reference, curve.levels[i], w));
    if (w > 1.0f) {
      EXPECT_LE(at, std::abs(errorAt(frame, reference, curve.levels[i], w - 1.0f)));
    }
    if (w < frame.renderer()->maxStrandPixels() && (i == 0 || w < curve.pixels[i - 1])) {
      EXPECT_LE(at, std::abs(errorAt(frame, reference, curve.levels[i], w + 1.0f)));
    }
  }
  EXPECT_GT(curve.pixels.front(), 4.0f) << "a 64th of the strands needs strands wider than the cap of an unmeasured hairstyle";

  // With the curve, every level measured holds the bound (between them the strands a wisp draws
  // rise a whole strand at a time, and the coverage with them unevenly).
  frame.renderer()->setCompensation(curve);
  for (float level : app::kCompensationLevels) {
    SCOPED_TRACE(level);
    EXPECT_LE(std::abs(errorAt(frame, reference, level, std::nullopt)), 0.05);
  }
}

// Below full density a renderer asked to reduce draws half the picture's width and height, shows
// that, and reads back the picture scaled up to its size; measured as it is drawn, every level
// holds the bound. At full density it draws the whole picture.
TEST_F(DensityCalibrationTest, AReducedPictureIsScaledUpAndItsMeasuredWidthsHoldTheBound) {
  constexpr glm::uvec2 kLarger{640, 480}; // reduced, 320x240: a picture of the hair too small to draw reduced
  const auto framed = linesAtRest(kLarger, true);
  app::RenderedFrame& frame = *framed;
  const app::RenderStyle style = app::styleOf(mScene);
  EXPECT_EQ(frame.renderer()->shownPicture().width, kLarger.x) << "full density: the whole picture";
  const app::CompensationCurve curve = app::measureCompensation(frame, *mPrepared, mScene.render.camera, style);
  ASSERT_EQ(curve.levels.size(), app::kCompensationLevels.size());
  const auto reference = frame.referencePictures(*mPrepared, mScene.render.camera, style);
  // Drawn reduced from the lowest level up to the first that does not hold there, at the whole
  // size from it on.
  ASSERT_TRUE(curve.reduced.front()) << "a 64th of the strands, wide, holds drawn reduced";
  EXPECT_TRUE(std::is_sorted(curve.reduced.begin(), curve.reduced.end(), std::greater<>()));
  frame.renderer()->setCompensation(curve);
  for (std::size_t i = 0; i < curve.levels.size(); ++i) {
    SCOPED_TRACE(curve.levels[i]);
    EXPECT_LE(std::abs(errorAt(frame, reference, curve.levels[i], std::nullopt)), 0.05);
    const engine::Presenter::Picture shown = frame.renderer()->shownPicture();
    EXPECT_EQ(shown.width, curve.reduced[i] ? kLarger.x / 2 : kLarger.x);
    EXPECT_EQ(shown.height, curve.reduced[i] ? kLarger.y / 2 : kLarger.y);
    EXPECT_EQ(frame.readPixels().size(), std::size_t{4} * kLarger.x * kLarger.y);
  }
}

// A measurement given a time for each picture ends at the first level whose picture took longer,
// the lowest always measured: with no time at all, the lowest level alone, after the ribbons'
// picture drawn in parts of a wisp, or of a 16th of the hairstyle where that is more.
TEST_F(DensityCalibrationTest, AMeasurementWithATimeForEachPictureEndsAtTheFirstThatTookLonger) {
  const auto framed = linesAtRest(kSize);
  app::RenderedFrame& frame = *framed;
  const app::RenderStyle style = app::styleOf(mScene);
  const std::vector<app::HairSource> hair = frame.hairSources();
  app::CompensationMeasure measure(context(), mPrepared->head->mesh(), hair, *frame.renderer(), mScene.render.camera,
                                   style, 0.0);
  std::size_t steps = 0;
  for (; steps < 1000 && !measure.done(); ++steps) measure.step();
  ASSERT_TRUE(measure.done());
  EXPECT_GT(steps, std::min<std::size_t>(mScene.wisps.size(), 16) + 1)
      << "the bare head, the ribbons' reference a wisp a step, at least a 16th of it, then the lowest level's pictures";
  ASSERT_EQ(measure.curve().levels.size(), 1u);
  EXPECT_EQ(measure.curve().levels.front(), app::kCompensationLevels.front());
  EXPECT_EQ(measure.curve().pixels.front(),
            app::measureCompensation(frame, *mPrepared, mScene.render.camera, style).pixels.front())
      << "the lowest level measured as a whole measurement measures it";
}

TEST_F(DensityCalibrationTest, CurvesAreInterpolatedInTheStrandsDrawnAndScaledWithTheView) {
  // In wisps of 64 strands, 1/8 draws 8 of each, 1/2 32, 1/4 16: halfway in log2 between them.
  const app::CompensationCurve curve{{0.125f, 0.5f}, {9.0f, 3.0f}, {false, false}, 100.0f};
  EXPECT_FLOAT_EQ(curve.pixelsAt(0.01f, 0.0f, 64), 9.0f) << "below the lowest level: its width";
  EXPECT_FLOAT_EQ(curve.pixelsAt(0.125f, 0.0f, 64), 9.0f);
  EXPECT_FLOAT_EQ(curve.pixelsAt(0.25f, 0.0f, 64), 6.0f);
  EXPECT_FLOAT_EQ(curve.pixelsAt(0.5f, 0.0f, 64), 3.0f);
  // 48 of 64 strands: log2(48 / 32) of the way from 3 pixels to 1 at 64 strands.
  EXPECT_FLOAT_EQ(curve.pixelsAt(0.75f, 0.0f, 64), 3.0f - 2.0f * std::log2(1.5f));
  EXPECT_FLOAT_EQ(curve.pixelsAt(1.0f, 0.0f, 64), 1.0f);
  EXPECT_FLOAT_EQ(curve.pixelsAt(0.25f, 150.0f, 64), 9.0f) << "a view 1.5 times as close, strands 1.5 times as wide";
  EXPECT_FLOAT_EQ(curve.pixelsAt(0.3f, 0.0f, 2), 9.0f) << "wisps of 2 strands draw one at 1/8 and at 0.3 alike";
  EXPECT_FLOAT_EQ(app::CompensationCurve{}.pixelsAt(0.1f, 0.0f, 64), 1.0f);
  // Drawn reduced as the level measured at or below is, the lowest's below them all.
  const app::CompensationCurve mixed{{0.125f, 0.5f}, {9.0f, 3.0f}, {true, false}, 100.0f};
  EXPECT_TRUE(mixed.reducedAt(0.01f));
  EXPECT_TRUE(mixed.reducedAt(0.3f));
  EXPECT_FALSE(mixed.reducedAt(0.5f));
  EXPECT_FALSE(mixed.reducedAt(0.9f));
  // Drawn at a level measured: the one at or below, the lowest below them all, and above them all
  // the level itself.
  EXPECT_EQ(app::measuredLevelFor(mixed, 0.01f), 0.125f);
  EXPECT_EQ(app::measuredLevelFor(mixed, 0.3f), 0.125f);
  EXPECT_EQ(app::measuredLevelFor(mixed, 0.5f), 0.5f);
  EXPECT_EQ(app::measuredLevelFor(mixed, 0.7f), 0.7f);
  EXPECT_FLOAT_EQ(mixed.pixelsAt(0.25f, 0.0f, 64), 9.0f) << "held from a level drawn reduced to one drawn whole";
}

} // namespace
} // namespace hs::test
