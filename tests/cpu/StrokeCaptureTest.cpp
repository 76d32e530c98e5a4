// StrokeCapture (§3.1-§3.4) on the built-in head: where a stroke may start, where its points go in
// 3D, and what style they get.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "Head.h"
#include "ScalpPatch.h"
#include "StrokeCapture.h"

using namespace hs::compute;

namespace {

class StrokeCaptureTest : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    sHead = makeProceduralHead().release();
    sPatch = new ScalpPatch(ScalpPatch::fit(*sHead));
  }
  static void TearDownTestSuite() {
    delete sPatch;
    delete sHead;
    sPatch = nullptr;
    sHead = nullptr;
  }

  static const Head& head() { return *sHead; }
  static const ScalpPatch& patch() { return *sPatch; }

  static Camera frontCamera() {
    return orbitCamera(sHead->skull().center, 0.7f, 0.0f, 15.0f, 1280, 720);
  }
  static Camera sideCamera() {
    return orbitCamera(sHead->skull().center, 0.7f, 90.0f, 10.0f, 1280, 720);
  }

  // A straight stroke from `from` to `to` in `n` samples with constant pressure.
  static Stroke line(const Camera& camera, glm::vec2 from, glm::vec2 to, int n = 40) {
    Stroke s;
    s.camera = camera;
    for (int k = 0; k < n; ++k) {
      const float t = static_cast<float>(k) / static_cast<float>(n - 1);
      StrokeSample sample;
      sample.screen = glm::mix(from, to, t);
      sample.time = 0.01 * k;
      s.samples.push_back(sample);
    }
    return s;
  }

  static std::string errorOf(const StrokeCapture& capture, const Stroke& stroke) {
    try {
      capture.capture(stroke);
    } catch (const CaptureError& e) {
      return e.what();
    }
    return "(no error)";
  }

  static inline Head* sHead = nullptr;
  static inline ScalpPatch* sPatch = nullptr;
};

} // namespace

TEST_F(StrokeCaptureTest, RootOnCrownIsOnPatch) {
  const Camera camera = frontCamera();
  const glm::vec2 rootPixel = camera.project(patch().position({0.5f, 0.3f}));
  const StrokeCapture capture(head(), patch());
  const CapturedWisp wisp = capture.capture(line(camera, rootPixel, rootPixel + glm::vec2(30.0f, 150.0f)));
  ASSERT_GE(wisp.points.size(), 2u);
  EXPECT_EQ(wisp.points[0].position, patch().position(wisp.rootUV));
  EXPECT_NEAR(wisp.rootUV.x, 0.5f, 0.01f);
  EXPECT_NEAR(wisp.rootUV.y, 0.3f, 0.01f);
  EXPECT_EQ(wisp.loopCount, 0u);
  // About 12 px apart on the screen.
  EXPECT_NEAR(static_cast<float>(wisp.points.size()), glm::length(glm::vec2(30.0f, 150.0f)) / 12.0f + 1.0f, 1.5f);
}

TEST_F(StrokeCaptureTest, StrokeInEmptySpaceIsOffTheScalp) {
  const StrokeCapture capture(head(), patch());
  const std::string error = errorOf(capture, line(frontCamera(), {60.0f, 50.0f}, {80.0f, 200.0f}));
  EXPECT_NE(error.find("off the scalp"), std::string::npos) << error;
  EXPECT_NE(error.find("(60, 50)"), std::string::npos) << error;
}

TEST_F(StrokeCaptureTest, StrokeStartingOnFaceIsOffTheScalp) {
  // Level with the eyes, a ray through the face goes on through the head and meets the patch at
  // the back of the head: that hit is hidden by the face and must not become a root.
  const Camera camera = orbitCamera(head().skull().center, 0.7f, 0.0f, 0.0f, 1280, 720);
  const SkullFrame& skull = head().skull();
  const glm::vec2 facePixel =
      camera.project(skull.center + skull.front * skull.radius - skull.up * 0.3f * skull.radius);
  const Ray ray = camera.rayThroughPixel(facePixel);
  const auto headHit = head().mesh().raycast(ray.origin, ray.direction);
  const auto patchHit = patch().raycast(ray.origin, ray.direction);
  ASSERT_TRUE(headHit.has_value());
  ASSERT_TRUE(patchHit.has_value());
  ASSERT_GT(patchHit->t, headHit->t + 0.05f);
  const StrokeCapture capture(head(), patch());
  const std::string error = errorOf(capture, line(camera, facePixel, facePixel + glm::vec2(0.0f, 100.0f)));
  EXPECT_NE(error.find("off the scalp"), std::string::npos) << error;
  EXPECT_NE(error.find("hidden behind the head"), std::string::npos) << error;

  // Lower on the face, from above, the ray misses the patch altogether.
  const Camera high = frontCamera();
  const glm::vec2 chinPixel =
      high.project(skull.center + skull.front * skull.radius - skull.up * 0.5f * skull.radius);
  const Ray chinRay = high.rayThroughPixel(chinPixel);
  ASSERT_TRUE(head().mesh().raycast(chinRay.origin, chinRay.direction).has_value());
  const std::string chinError = errorOf(capture, line(high, chinPixel, chinPixel + glm::vec2(0.0f, 100.0f)));
  EXPECT_NE(chinError.find("off the scalp"), std::string::npos) << chinError;
}

TEST_F(StrokeCaptureTest, StrokeAcrossHeadStaysOutside) {
  const Camera camera = sideCamera();
  const glm::vec2 rootPixel = camera.project(patch().position({0.65f, 0.35f}));
  const CaptureOptions options;
  const StrokeCapture capture(head(), patch(), {}, options);
  const Stroke stroke = line(camera, rootPixel, rootPixel + glm::vec2(-40.0f, 320.0f), 80);
  const CapturedWisp wisp = capture.capture(stroke);
  ASSERT_GT(wisp.points.size(), 10u);
  int onHead = 0;
  for (std::size_t k = 1; k < wisp.points.size(); ++k) {
    const glm::vec3 p = wisp.points[k].position;
    const float d = head().signedDistance(p);
    EXPECT_GE(d, 0.99f * options.surfaceMargin) << "point " << k;
    if (d < 3.0f * options.surfaceMargin) ++onHead;
    // The hair stays under the pen: lying on the visible surface moves it only by the margin.
    const float t = static_cast<float>(k) / static_cast<float>(wisp.points.size() - 1);
    const glm::vec2 drawn = glm::mix(rootPixel, rootPixel + glm::vec2(-40.0f, 320.0f), t);
    EXPECT_LT(glm::length(camera.project(p) - drawn), 12.0f) << "point " << k;
  }
  EXPECT_GT(onHead, 5); // the stroke really crossed the head
}

TEST_F(StrokeCaptureTest, NaNPressureNamesSample) {
  const Camera camera = frontCamera();
  const glm::vec2 rootPixel = camera.project(patch().position({0.5f, 0.3f}));
  Stroke stroke = line(camera, rootPixel, rootPixel + glm::vec2(0.0f, 150.0f));
  stroke.samples[12].pressure = std::nanf("");
  const StrokeCapture capture(head(), patch());
  EXPECT_EQ(errorOf(capture, stroke), "sample 12: pressure is NaN");
  stroke.samples[12].pressure = 1.5f;
  EXPECT_NE(errorOf(capture, stroke).find("sample 12: pressure is 1.5"), std::string::npos);
  stroke.samples[12].pressure = 0.5f;
  stroke.samples[3].tiltY = INFINITY;
  EXPECT_EQ(errorOf(capture, stroke), "sample 3: tiltY is +infinity");
  stroke.samples[3].tiltY = 0.0f;
  stroke.samples[7].screen.x = std::nanf("");
  EXPECT_EQ(errorOf(capture, stroke), "sample 7: screen.x is NaN");
}

TEST_F(StrokeCaptureTest, DegenerateStrokesAreRejected) {
  const Camera camera = frontCamera();
  const glm::vec2 rootPixel = camera.project(patch().position({0.5f, 0.3f}));
  const StrokeCapture capture(head(), patch());
  Stroke one = line(camera, rootPixel, rootPixel + glm::vec2(0.0f, 100.0f));
  one.samples.resize(1);
  EXPECT_NE(errorOf(capture, one).find("expected at least 2"), std::string::npos);
  const Stroke still = line(camera, rootPixel, rootPixel + glm::vec2(0.5f, 0.5f));
  EXPECT_NE(errorOf(capture, still).find("zero length"), std::string::npos);
}

TEST_F(StrokeCaptureTest, PressureRampIncreasesCloseness) {
  const Camera camera = frontCamera();
  const glm::vec2 rootPixel = camera.project(patch().position({0.5f, 0.3f}));
  Stroke stroke = line(camera, rootPixel, rootPixel + glm::vec2(20.0f, 200.0f));
  for (std::size_t k = 0; k < stroke.samples.size(); ++k) {
    stroke.samples[k].pressure = static_cast<float>(k) / static_cast<float>(stroke.samples.size() - 1);
  }
  const StrokeCapture capture(head(), patch());
  const CapturedWisp wisp = capture.capture(stroke);
  ASSERT_GT(wisp.points.size(), 3u);
  for (std::size_t k = 1; k < wisp.points.size(); ++k) {
    EXPECT_GT(wisp.points[k].closeness, wisp.points[k - 1].closeness) << "point " << k;
  }
  const StyleMapping style;
  EXPECT_EQ(wisp.points.front().closeness, style.pressureToCloseness(0.0f));
  EXPECT_EQ(wisp.points.back().closeness, style.pressureToCloseness(1.0f));
}

TEST_F(StrokeCaptureTest, TiltSetsFuzziness) {
  StrokeSample upright;
  EXPECT_EQ(StrokeCapture::tiltMagnitudeDegrees(upright), 0.0f);
  StrokeSample leaning;
  leaning.tiltX = 40.0f;
  EXPECT_NEAR(StrokeCapture::tiltMagnitudeDegrees(leaning), 40.0f, 1e-4f);
  leaning.tiltY = -30.0f;
  const float tx = std::tan(glm::radians(40.0f));
  const float ty = std::tan(glm::radians(30.0f));
  EXPECT_NEAR(StrokeCapture::tiltMagnitudeDegrees(leaning),
              glm::degrees(std::atan(std::sqrt(tx * tx + ty * ty))), 1e-4f);
  const StrokeCapture capture(head(), patch());
  EXPECT_EQ(capture.fuzzinessFor(upright), 0.0f);
  leaning.tiltY = 0.0f;
  leaning.tiltX = 80.0f;
  EXPECT_EQ(capture.fuzzinessFor(leaning), 1.0f);
}

TEST_F(StrokeCaptureTest, LongStrokeIsCappedAtMaxControlPoints) {
  const Camera camera = frontCamera();
  const glm::vec2 rootPixel = camera.project(patch().position({0.5f, 0.3f}));
  CaptureOptions options;
  options.maxControlPoints = 10;
  const StrokeCapture capture(head(), patch(), {}, options);
  const Stroke stroke = line(camera, rootPixel, rootPixel + glm::vec2(0.0f, 300.0f));
  const CapturedWisp wisp = capture.capture(stroke);
  ASSERT_EQ(wisp.points.size(), 10u);
  // The whole stroke is kept: the last point is under the last sample.
  EXPECT_LT(glm::length(camera.project(wisp.points.back().position) - stroke.samples.back().screen), 12.0f);
}

TEST_F(StrokeCaptureTest, DrawnLoopBecomesHelix) {
  // From the crown the stroke rises into the air above the head, loops once and goes on up-right,
  // clear of the head, so the helix is not disturbed by the surface margin.
  const Camera camera = frontCamera();
  const glm::vec2 rootPixel = camera.project(patch().position({0.5f, 0.3f}));
  Stroke stroke;
  stroke.camera = camera;
  constexpr float kPi = std::numbers::pi_v<float>;
  const float r = 40.0f;
  const float b = 14.0f;
  for (int k = 0; k <= 60; ++k) { // a trochoid going up the screen (-y)
    const float a = (2.0f * kPi + 1.5f) * static_cast<float>(k) / 60.0f;
    StrokeSample s;
    s.screen = rootPixel + glm::vec2(r * (1.0f - std::cos(a)), -(b * a + r * std::sin(a)));
    s.time = 0.01 * k;
    stroke.samples.push_back(s);
  }
  const StrokeCapture capture(head(), patch());
  const CapturedWisp wisp = capture.capture(stroke);
  EXPECT_EQ(wisp.loopCount, 1u);
  // The loop now leaves the drawing plane by its radius: the mean distance of the loop's points
  // from its axis, less than the trochoid's r.
  const float rootDepth = camera.viewDepth(wisp.points[0].position);
  float maxOffPlane = 0.0f;
  for (const CapturedPoint& p : wisp.points) maxOffPlane = std::max(maxOffPlane, std::abs(camera.viewDepth(p.position) - rootDepth));
  const float pixelSize = 2.0f * 0.7f * std::tan(glm::radians(35.0f * 0.5f)) / 720.0f;
  EXPECT_GT(maxOffPlane, 0.3f * r * pixelSize);
  EXPECT_LT(maxOffPlane, 1.2f * r * pixelSize);
  for (std::size_t k = 1; k < wisp.points.size(); ++k) {
    EXPECT_GE(head().signedDistance(wisp.points[k].position), 0.99f * CaptureOptions{}.surfaceMargin);
  }
}

TEST_F(StrokeCaptureTest, IdenticalInputGivesBitIdenticalOutput) {
  const Camera camera = sideCamera();
  const glm::vec2 rootPixel = camera.project(patch().position({0.65f, 0.35f}));
  Stroke stroke = line(camera, rootPixel, rootPixel + glm::vec2(-40.0f, 320.0f), 80);
  for (std::size_t k = 0; k < stroke.samples.size(); ++k) {
    stroke.samples[k].pressure = 0.3f + 0.005f * static_cast<float>(k);
    stroke.samples[k].tiltX = 0.4f * static_cast<float>(k);
  }
  const CapturedWisp a = StrokeCapture(head(), patch()).capture(stroke);
  const CapturedWisp b = StrokeCapture(head(), patch()).capture(stroke);
  ASSERT_EQ(a.points.size(), b.points.size());
  EXPECT_EQ(std::memcmp(&a.rootUV, &b.rootUV, sizeof(a.rootUV)), 0);
  EXPECT_EQ(std::memcmp(a.points.data(), b.points.data(), a.points.size() * sizeof(CapturedPoint)), 0);
  EXPECT_EQ(a.loopCount, b.loopCount);
}

TEST_F(StrokeCaptureTest, RejectsUnusableOptions) {
  CaptureOptions spacing;
  spacing.pointSpacingPixels = 0.0f;
  EXPECT_THROW(StrokeCapture(head(), patch(), {}, spacing), std::invalid_argument);
  CaptureOptions count;
  count.maxControlPoints = 1;
  EXPECT_THROW(StrokeCapture(head(), patch(), {}, count), std::invalid_argument);
}
