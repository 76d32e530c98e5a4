// Capture (§3.1-§3.4): a validated pen stroke becomes a skeleton strand. The root is the first
// sample's ray hit on the scalp patch; later points are lifted onto the invisible plane through the
// root facing the camera, or onto the visible head surface where the head is in front of that plane
// (the paper's depth buffer); loops become helices; pressure and tilt become closeness and
// fuzziness. Everything is plain float arithmetic in a fixed order, so a replayed stroke gives
// bit-identical points.
#include "StrokeCapture.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "Head.h"
#include "ScalpPatch.h"

namespace hs::compute {

namespace {

// A stroke whose samples all lie this close to the first (pixels) has no direction to draw.
constexpr float kMinStrokeLengthPixels = 1.0f;
// How far (in skull radii) the patch hit may lie behind the head's visible surface and still count
// as visible: the patch sits a few millimetres above the skin but may dip slightly between its
// control points.
constexpr float kRootHiddenTolerance = 0.03f;

std::string formatNumber(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string pixelText(glm::vec2 p) {
  return "(" + formatNumber(p.x) + ", " + formatNumber(p.y) + ")";
}

void checkFinite(std::size_t index, const char* field, double v) {
  if (std::isfinite(v)) return;
  const char* what = std::isnan(v) ? "NaN" : (v > 0 ? "+infinity" : "-infinity");
  throw CaptureError("sample " + std::to_string(index) + ": " + field + " is " + what);
}

void validate(const Stroke& stroke) {
  const Camera& c = stroke.camera;
  if (c.width <= 0 || c.height <= 0) {
    throw CaptureError("stroke camera has size " + std::to_string(c.width) + "x" +
                       std::to_string(c.height) + ", expected positive width and height");
  }
  if (!(glm::length(c.target - c.eye) > 0.0f)) {
    throw CaptureError("stroke camera eye and target coincide");
  }
  const auto& samples = stroke.samples;
  if (samples.size() < 2) {
    throw CaptureError("stroke has " + std::to_string(samples.size()) +
                       " sample(s), expected at least 2");
  }
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const StrokeSample& s = samples[k];
    checkFinite(k, "screen.x", s.screen.x);
    checkFinite(k, "screen.y", s.screen.y);
    checkFinite(k, "pressure", s.pressure);
    checkFinite(k, "tiltX", s.tiltX);
    checkFinite(k, "tiltY", s.tiltY);
    checkFinite(k, "time", s.time);
    if (s.pressure < 0.0f || s.pressure > 1.0f) {
      throw CaptureError("sample " + std::to_string(k) + ": pressure is " +
                         formatNumber(s.pressure) + ", expected a value in [0,1]");
    }
  }
  float extent = 0.0f;
  for (const StrokeSample& s : samples) extent = std::max(extent, glm::length(s.screen - samples[0].screen));
  if (extent <= kMinStrokeLengthPixels) {
    throw CaptureError("stroke has zero length: all " + std::to_string(samples.size()) +
                       " samples lie within " + formatNumber(kMinStrokeLengthPixels) +
                       " px of " + pixelText(samples[0].screen));
  }
}

// Resamples the stroke at equal arc-length steps of about `spacing` pixels, at most `maxPoints`
// points; the first and last samples are kept exactly. Pressure and tilt are interpolated linearly
// along the arc.
std::vector<StrokeSample> resample(const std::vector<StrokeSample>& samples, float spacing,
                                   std::size_t maxPoints) {
  std::vector<float> arc(samples.size(), 0.0f);
  for (std::size_t k = 1; k < samples.size(); ++k) {
    arc[k] = arc[k - 1] + glm::length(samples[k].screen - samples[k - 1].screen);
  }
  const float total = arc.back();
  std::size_t steps = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(total / spacing)));
  steps = std::min(steps, maxPoints - 1); // a long stroke gets a wider spacing, not a cut end

  std::vector<StrokeSample> out;
  out.reserve(steps + 1);
  out.push_back(samples.front());
  std::size_t seg = 0;
  for (std::size_t m = 1; m < steps; ++m) {
    const float s = total * static_cast<float>(m) / static_cast<float>(steps);
    while (seg + 2 < samples.size() && arc[seg + 1] < s) ++seg;
    const float len = arc[seg + 1] - arc[seg];
    const float t = len > 0.0f ? std::clamp((s - arc[seg]) / len, 0.0f, 1.0f) : 0.0f;
    const StrokeSample& a = samples[seg];
    const StrokeSample& b = samples[seg + 1];
    StrokeSample r;
    r.screen = glm::mix(a.screen, b.screen, t);
    r.pressure = std::clamp(a.pressure + (b.pressure - a.pressure) * t, 0.0f, 1.0f);
    r.tiltX = a.tiltX + (b.tiltX - a.tiltX) * t;
    r.tiltY = a.tiltY + (b.tiltY - a.tiltY) * t;
    r.time = a.time + (b.time - a.time) * static_cast<double>(t);
    out.push_back(r);
  }
  out.push_back(samples.back());
  return out;
}

} // namespace

StrokeCapture::StrokeCapture(const Head& head, const ScalpPatch& patch, StyleMapping style,
                             CaptureOptions options)
    : mHead(head), mPatch(patch), mStyle(style), mOptions(options) {
  if (!(mOptions.pointSpacingPixels > 0.0f) || !std::isfinite(mOptions.pointSpacingPixels)) {
    throw std::invalid_argument("capture pointSpacingPixels is " +
                                formatNumber(mOptions.pointSpacingPixels) + ", expected > 0");
  }
  if (mOptions.maxControlPoints < 2) {
    throw std::invalid_argument("capture maxControlPoints is " +
                                std::to_string(mOptions.maxControlPoints) + ", expected >= 2");
  }
  if (!(mOptions.surfaceMargin >= 0.0f) || !std::isfinite(mOptions.surfaceMargin)) {
    throw std::invalid_argument("capture surfaceMargin is " +
                                formatNumber(mOptions.surfaceMargin) + ", expected >= 0");
  }
}

float StrokeCapture::tiltMagnitudeDegrees(const StrokeSample& s) {
  // Tablets report tilt as two angles, each the pen's lean projected on one axis; the pen's angle
  // from the tablet normal combines their tangents, not the angles themselves.
  const float tx = std::tan(glm::radians(s.tiltX));
  const float ty = std::tan(glm::radians(s.tiltY));
  return glm::degrees(std::atan(std::sqrt(tx * tx + ty * ty)));
}

float StrokeCapture::closenessFor(const StrokeSample& s) const {
  return mStyle.pressureToCloseness(s.pressure);
}

float StrokeCapture::fuzzinessFor(const StrokeSample& s) const {
  return mStyle.tiltToFuzziness(tiltMagnitudeDegrees(s));
}

CapturedWisp StrokeCapture::capture(const Stroke& stroke) const {
  validate(stroke);
  const Camera& camera = stroke.camera;
  const glm::vec2 rootPixel = stroke.samples.front().screen;

  // §3.1: the root must be on the patch where the user sees it, not on patch hidden by the head.
  const Ray rootRay = camera.rayThroughPixel(rootPixel);
  const auto patchHit = mPatch.raycast(rootRay.origin, rootRay.direction);
  if (!patchHit) {
    throw CaptureError("stroke starts off the scalp at pixel " + pixelText(rootPixel));
  }
  if (const auto headHit = mHead.raycast(rootRay.origin, rootRay.direction)) {
    if (patchHit->t > headHit->t + kRootHiddenTolerance * mHead.skull().radius) {
      throw CaptureError("stroke starts off the scalp at pixel " + pixelText(rootPixel) +
                         ": the scalp under it is hidden behind the head");
    }
  }

  CapturedWisp wisp;
  wisp.rootUV = patchHit->uv;
  const glm::vec3 root = mPatch.position(wisp.rootUV);

  const std::vector<StrokeSample> samples =
      resample(stroke.samples, mOptions.pointSpacingPixels, mOptions.maxControlPoints);
  std::vector<glm::vec2> screen(samples.size());
  std::transform(samples.begin(), samples.end(), screen.begin(),
                 [](const StrokeSample& s) { return s.screen; });
  // §3.4 works on the stroke as the user saw it.
  const std::vector<Loop> loops = findLoops(screen, mOptions.loops);

  // §3.2: lift to 3D.
  const glm::vec3 forward = camera.forward();
  const float margin = mOptions.surfaceMargin;
  std::vector<glm::vec3> positions(samples.size());
  positions[0] = root;
  for (std::size_t k = 1; k < samples.size(); ++k) {
    const Ray ray = camera.rayThroughPixel(samples[k].screen);
    // The invisible plane through the root facing the camera; every pixel ray of a camera looks
    // forward, so the denominator is positive.
    const float t = glm::dot(root - ray.origin, forward) / glm::dot(ray.direction, forward);
    glm::vec3 p = ray.origin + t * ray.direction;
    // Where the head's visible surface is in front of the plane and the plane point is in or
    // against the head, the hair lies on that surface, under the pen: pushing the plane point
    // out along the gradient instead could move it far from where it was drawn.
    if (mHead.signedDistance(p) < margin) {
      const auto headHit = mHead.raycast(ray.origin, ray.direction);
      if (headHit && headHit->t < t) p = headHit->position;
    }
    positions[k] = mHead.pushOutside(p, margin);
  }

  for (const Loop& loop : loops) {
    loopToHelix(positions, loop, forward, mOptions.helixPitchFactor);
    ++wisp.loopCount;
  }
  if (!loops.empty()) {
    for (std::size_t k = 1; k < positions.size(); ++k) positions[k] = mHead.pushOutside(positions[k], margin);
  }

  wisp.points.resize(samples.size());
  for (std::size_t k = 0; k < samples.size(); ++k) {
    wisp.points[k].position = positions[k];
    wisp.points[k].closeness = closenessFor(samples[k]);
    wisp.points[k].fuzziness = fuzzinessFor(samples[k]);
  }
  return wisp;
}

} // namespace hs::compute
