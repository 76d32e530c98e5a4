// The demo hairstyle is generated the way an artist would draw it, not stored: for each root on a
// jittered grid over the scalp patch, a "combed" 3D path (leaving the scalp, lying on the head,
// then falling with gravity to the shoulders) says where the hair should go; the stroke is that
// path as seen from an orbit camera, redrawn on the screen with waves or loops, pressure and tilt.
// Each candidate view is tried the way the artist would check it: the stroke is captured, and the
// view is kept only if the captured strand follows the meant path, stays near the head and hangs
// down (a plane through the root facing a bad view turns a wisp into a stick pointing away).
// Only the 2D strokes and their cameras end up in the scene, so capture decides the 3D shape.
// Longer than 400 lines because it is content: the demo hairstyle (roots, combed paths, waves and
// loops, the views that draw them) and its key frames, written out as the rules an artist follows.
#include "DemoScene.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <numbers>
#include <optional>
#include <vector>

#include "Head.h"
#include "ScalpPatch.h"
#include "StrokeCapture.h"

namespace hs::compute {
namespace {

// PCG32 (O'Neill): std:: distributions differ between standard libraries, this does not.
class Pcg32 {
public:
  explicit Pcg32(std::uint64_t seed) {
    next();
    mState += seed;
    next();
  }
  std::uint32_t next() {
    const std::uint64_t old = mState;
    mState = old * 6364136223846793005ull + kIncrement;
    const auto xorshifted = static_cast<std::uint32_t>(((old >> 18u) ^ old) >> 27u);
    const auto rot = static_cast<std::uint32_t>(old >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((32u - rot) & 31u));
  }
  float uniform() { return static_cast<float>(next() >> 8) * (1.0f / 16777216.0f); } // [0,1)
  float range(float lo, float hi) { return lo + (hi - lo) * uniform(); }
  bool chance(float p) { return uniform() < p; }

private:
  static constexpr std::uint64_t kIncrement = 1442695040888963407ull;
  std::uint64_t mState = 0;
};

constexpr float kPi = std::numbers::pi_v<float>;
constexpr int kWidth = 1280;
constexpr int kHeight = 720;
constexpr float kFovY = 35.0f;
constexpr float kCameraDistance = 0.85f;
constexpr glm::vec3 kOrbitTarget{0.0f, -0.04f, -0.005f};
constexpr int kGridU = 15;    // roots across, ear to ear
constexpr int kGridV = 10;    // roots along, forehead to nape
constexpr float kPartU = 0.4f; // the side parting, left of the middle
constexpr float kFramePixels = 40.0f;  // strokes stay this far inside the image (waves, loops)
constexpr float kSampleSpacing = 7.0f; // pixels between tablet samples
constexpr float kPenSpeed = 450.0f;    // pixels per second

// What a tablet reports: positions to 1/100 pixel, pressure to 1/1000, tilt in whole degrees,
// time in milliseconds. Also keeps the scene file short.
float tabletRound(float v, float step) { return std::round(v / step) * step; }
glm::vec2 tabletPixel(glm::vec2 p) { return {tabletRound(p.x, 0.01f), tabletRound(p.y, 0.01f)}; }

enum class Region { Fringe, Top, Side, Back };
enum class Shape { Straight, Wavy, Curled };
enum class PressureProfile { Constant, Rising, Falling };

Region regionOf(glm::vec2 uv) {
  const float lateral = std::abs(uv.x - 0.5f);
  if (uv.y > 0.6f) return Region::Back;
  if (lateral > 0.36f) return Region::Side;
  // The fringe grows right of the parting and is swept to the right; left of it the front hair
  // is combed back over the side like the top.
  if (uv.y < 0.2f && uv.x > kPartU && lateral < 0.3f) return Region::Fringe;
  return Region::Top;
}

// Variations of the demo hairstyle for the key-frame demo: the same roots and strokes drawn the same
// way, combed differently.
struct Hairdo {
  bool fringeToTheLeft = false; // the fringe swept to the left temple instead of the right
  float extraLength = 0.0f;     // hair ends this much lower (scene units); the fringe stays
  bool sweptBack = false;       // everything combed straight back off the face
};

// How a strand is combed: where it goes at its root, how strongly gravity pulls it, how far it
// goes at most and the height at which it ends (shoulders, or above the eyebrows for the fringe).
struct Comb {
  glm::vec3 flow{0.0f, -1.0f, 0.0f};
  float gravity = 1.0f;
  float maxLength = 0.4f;
  float tipY = -0.15f;
  bool lieFlat = false; // held against the head all the way (the fringe)
  float steer = 0.0f;   // how strongly the comb turns the hair toward `flow` on the head
};

Comb combFor(Region region, glm::vec2 uv, glm::vec3 root, Pcg32& rng, const Hairdo& hairdo) {
  const float side = uv.x < kPartU ? -1.0f : 1.0f;
  Comb comb;
  comb.tipY = rng.range(-0.165f, -0.12f) - hairdo.extraLength; // shoulder length, or longer
  comb.maxLength += 1.5f * hairdo.extraLength;
  if (hairdo.sweptBack) {
    // Off the face and over the crown, down the back of the head.
    comb.flow = {0.4f * root.x, 0.2f, -1.0f};
    comb.steer = 0.08f;
    return comb;
  }
  switch (region) {
  case Region::Fringe:
    if (root.y < 0.06f) {
      // Right at the hairline there is no room above the eyebrows: swept back over the temple.
      comb.flow = {0.6f, -0.3f, -1.0f};
      comb.steer = 0.1f;
      break;
    }
    comb.flow = {hairdo.fringeToTheLeft ? -1.0f : 1.0f, -0.3f, -0.1f}; // across the forehead to a temple
    comb.gravity = 0.35f;
    comb.maxLength = rng.range(0.08f, 0.11f);
    comb.tipY = 0.052f; // above the eyebrows
    comb.lieFlat = true;
    break;
  case Region::Top:
    // From the parting down over the side, behind the ear rather than over the face.
    // Behind the crown it goes back more than sideways.
    comb.flow = {side, 0.1f, -0.5f - 1.5f * std::max(uv.y - 0.35f, 0.0f)};
    break;
  case Region::Side: comb.flow = {side * 0.35f, -1.0f, -0.5f}; break;
  case Region::Back: comb.flow = {root.x * 3.0f, -1.0f, -0.3f}; break;
  }
  return comb;
}

// A strand combed from the root along `flow`: it leaves the scalp at a shallow angle, lies on the
// head (never closer than `kLift`, never heading into it) and bends under gravity more and more
// toward the tip, so it falls straight down once it is past the head.
std::vector<glm::vec3> combedPath(const Head& head, glm::vec3 root, glm::vec3 normal,
                                  const Comb& comb) {
  constexpr float kStep = 0.004f;
  constexpr float kLift = 0.005f;
  const glm::vec3 flow = comb.flow;
  glm::vec3 dir = glm::normalize(flow - normal * glm::dot(flow, normal) + 0.15f * normal);
  std::vector<glm::vec3> path{root};
  glm::vec3 q = root;
  for (float s = kStep; s <= comb.maxLength; s += kStep) {
    const float w = std::min(s / 0.25f, 1.0f);
    dir = glm::normalize(dir + glm::vec3(0.0f, -1.0f, 0.0f) * comb.gravity * (0.03f + 0.25f * w));
    // A comb keeps turning the hair toward `flow` while it lies on the head.
    if (comb.steer > 0.0f && head.signedDistance(q) < kLift + 0.005f)
      dir = glm::normalize(dir + comb.steer * glm::normalize(flow));
    q = head.pushOutside(q + dir * kStep, kLift);
    // Hair rests on the head where the surface under it faces up (and the fringe is held flat
    // on the forehead): a straight step off a curved scalp is drawn back onto it. Below the
    // widest part of the head it hangs free.
    glm::vec3 g = head.gradient(q);
    const float above = head.signedDistance(q) - kLift;
    if (above > 0.0f && above < 0.02f && (comb.lieFlat || g.y > 0.1f)) {
      q -= above * g;
      g = head.gradient(q);
    }
    const float inward = glm::dot(dir, g);
    if (inward < 0.0f) dir = glm::normalize(dir - inward * g);
    path.push_back(q);
    // The fringe may come lower at the temples than over the eyes.
    if (q.y < comb.tipY && (!comb.lieFlat || std::abs(q.x) < 0.055f)) break;
    if (comb.lieFlat && q.y < comb.tipY - 0.025f) break;
  }
  return path;
}

std::vector<Camera> sketchCameras() {
  std::vector<Camera> cameras;
  for (float elevation : {5.0f, 30.0f, 55.0f})
    for (int k = 0; k < 12; ++k)
      cameras.push_back(orbitCamera(kOrbitTarget, kCameraDistance, 30.0f * static_cast<float>(k),
                                    elevation, kWidth, kHeight, kFovY));
  return cameras;
}

bool insideFrame(glm::vec2 p) {
  return p.x > kFramePixels && p.y > kFramePixels && p.x < float(kWidth) - kFramePixels &&
         p.y < float(kHeight) - kFramePixels;
}

// Distance along the ray to the head's surface (sphere tracing its signed distance), at most tMax.
float traceHead(const Head& head, const Ray& ray, float tMax) {
  float t = 0.0f;
  for (int i = 0; i < 64 && t < tMax; ++i) {
    const float d = head.signedDistance(ray.origin + t * ray.direction);
    if (d < 1e-4f) break;
    t += d;
  }
  return t;
}

// Where capture will put a path point drawn in `camera`: on the plane through the root facing the
// camera, or on the head's visible surface where that is in front of the plane. The head surface
// is found by sphere tracing the signed distance (capture ray casts the mesh; the two agree to
// about the mesh resolution, plenty for choosing a view).
glm::vec3 liftedPixel(const Head& head, const Camera& camera, glm::vec3 root, glm::vec2 pixel) {
  const Ray ray = camera.rayThroughPixel(pixel);
  const glm::vec3 forward = camera.forward();
  const float tPlane = glm::dot(root - ray.origin, forward) / glm::dot(ray.direction, forward);
  const glm::vec3 onPlane = ray.origin + tPlane * ray.direction;
  if (head.signedDistance(onPlane) >= 0.0f) return onPlane;
  const float t = traceHead(head, ray, tPlane);
  return ray.origin + std::min(t, tPlane) * ray.direction;
}

glm::vec3 liftedPoint(const Head& head, const Camera& camera, glm::vec3 root, glm::vec3 q) {
  return liftedPixel(head, camera, root, camera.project(q));
}

// The cameras an artist might draw this wisp in, best first: the root faces it, and capture's lifting (onto the plane through the
// root facing the camera, or the visible head) puts the stroke back close to the path that was
// meant. Scored on every third path point: plenty to rank views, and it keeps the demo quick.
std::vector<std::size_t> rankCameras(const std::vector<Camera>& cameras, const Head& head,
                                     const std::vector<glm::vec3>& path, glm::vec3 normal) {
  const glm::vec3 root = path.front();
  struct Candidate {
    float deviation; // mean distance between the meant path and where capture will put it
    std::size_t camera;
  };
  std::vector<Candidate> candidates;
  for (std::size_t c = 0; c < cameras.size(); ++c) {
    const Camera& camera = cameras[c];
    const float facing = glm::dot(normal, glm::normalize(camera.eye - root));
    if (facing < 0.15f) continue;
    bool framed = true;
    for (const glm::vec3& q : path) framed = framed && insideFrame(camera.project(q));
    if (!framed) continue;
    float deviation = 0.0f;
    float count = 0.0f;
    for (std::size_t k = 0; k < path.size(); k += 3) {
      deviation += glm::length(liftedPoint(head, camera, root, path[k]) - path[k]);
      count += 1.0f;
    }
    candidates.push_back({deviation / count, c});
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.deviation < b.deviation; });
  std::vector<std::size_t> ranked;
  for (const Candidate& candidate : candidates) ranked.push_back(candidate.camera);
  return ranked;
}

// Whether capture finds this root where the camera sees it: on the patch, not behind the head
// (the head found by sphere tracing, a little stricter than capture's test against the mesh).
bool rootVisible(const Camera& camera, const Head& head, const ScalpPatch& patch, glm::vec3 root) {
  const Ray ray = camera.rayThroughPixel(tabletPixel(camera.project(root)));
  const auto hit = patch.raycast(ray.origin, ray.direction);
  if (!hit || glm::length(hit->position - root) > 0.002f) return false;
  return hit->t < traceHead(head, ray, hit->t + 0.01f) + 0.001f;
}

// The projected path as a polyline with arc length, for drawing along it.
class ScreenPath {
public:
  explicit ScreenPath(std::vector<glm::vec2> points) : mPoints(std::move(points)) {
    mArc.assign(mPoints.size(), 0.0f);
    for (std::size_t k = 1; k < mPoints.size(); ++k)
      mArc[k] = mArc[k - 1] + glm::length(mPoints[k] - mPoints[k - 1]);
  }
  float length() const { return mArc.back(); }
  glm::vec2 at(float s) const {
    const std::size_t k = segment(s);
    const float len = mArc[k + 1] - mArc[k];
    const float t = len > 0.0f ? std::clamp((s - mArc[k]) / len, 0.0f, 1.0f) : 0.0f;
    return glm::mix(mPoints[k], mPoints[k + 1], t);
  }
  // Smoothed over a few pixels, so waves and loops do not kink at the path's vertices.
  glm::vec2 tangent(float s) const {
    const glm::vec2 d = at(std::min(s + 6.0f, length())) - at(std::max(s - 6.0f, 0.0f));
    return glm::length(d) > 0.0f ? glm::normalize(d) : glm::vec2(0.0f, 1.0f);
  }

private:
  std::size_t segment(float s) const {
    const auto it = std::upper_bound(mArc.begin(), mArc.end(), s);
    const auto k = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - mArc.begin() - 1, 0));
    return std::min(k, mPoints.size() - 2);
  }
  std::vector<glm::vec2> mPoints;
  std::vector<float> mArc;
};

struct WispPlan {
  Shape shape = Shape::Straight;
  PressureProfile pressure = PressureProfile::Constant;
  float basePressure = 0.5f;
  bool fuzzy = false;
  float waveAmplitude = 0.0f; // pixels
  float waveLength = 80.0f;   // pixels
  float waveRamp = 60.0f;     // pixels from the root over which the waves grow in
  float phase = 0.0f;
  int loops = 0;
  float loopRadius = 22.0f; // pixels
  float loopSide = 1.0f;    // which side of the stroke the loops turn to
  float loopStart = 0.45f;  // fraction of the stroke where the curls begin
};

float pressureAt(const WispPlan& plan, float w) {
  const float wobble = 0.02f * std::sin(9.0f * w + plan.phase);
  float p = plan.basePressure;
  if (plan.pressure == PressureProfile::Rising) p = plan.basePressure + 0.4f * w - 0.1f; // fans out
  if (plan.pressure == PressureProfile::Falling) p = plan.basePressure + 0.3f * (1.0f - w);
  return std::clamp(p + wobble, 0.0f, 1.0f);
}

// A loop as a hand draws it: one turn of a trochoid, moving on along the stroke by a little less
// than its size per turn, so the end crosses the start and the enclosed polygon is round.
std::vector<glm::vec2> loopPoints(glm::vec2 base, glm::vec2 tangent, glm::vec2 side, float radius,
                                  float advancePerRadian) {
  constexpr int kLoopSamples = 20;
  std::vector<glm::vec2> points;
  for (int j = 1; j <= kLoopSamples; ++j) {
    const float theta = 2.0f * kPi * static_cast<float>(j) / float(kLoopSamples);
    const float along = advancePerRadian * theta + radius * std::sin(theta);
    const float across = radius * (1.0f - std::cos(theta));
    points.push_back(base + along * tangent + across * side);
  }
  return points;
}

Stroke drawStroke(const Camera& camera, const ScreenPath& path, const WispPlan& plan) {
  const float total = path.length();
  const float advance = 0.25f * plan.loopRadius; // per radian: 2 pi * advance per loop
  std::vector<float> loopAt;
  for (int k = 0; k < plan.loops; ++k)
    loopAt.push_back(total * (plan.loopStart + (0.9f - plan.loopStart) *
                                                   (static_cast<float>(k) + 0.3f) /
                                                   float(plan.loops)));

  Stroke stroke;
  stroke.camera = camera;
  double time = 0.0;
  glm::vec2 previous = path.at(0.0f);
  const auto emit = [&](glm::vec2 p, float w) {
    time += static_cast<double>(glm::length(p - previous) / kPenSpeed);
    previous = p;
    StrokeSample s;
    s.screen = tabletPixel(p);
    s.pressure = tabletRound(pressureAt(plan, w), 0.001f);
    if (plan.fuzzy) {
      // The pen leans over a little more toward the tip: 20-30 degrees from vertical, a wisp
      // that frays a little rather than a tangle.
      s.tiltX = std::round(19.0f + 9.0f * w);
      s.tiltY = std::round(8.0f + 3.0f * std::sin(5.0f * w + plan.phase));
    } else {
      s.tiltX = std::round(4.0f + 3.0f * std::sin(4.0f * w + plan.phase));
      s.tiltY = std::round(-3.0f + 2.0f * std::cos(3.0f * w + plan.phase));
    }
    s.time = std::round(time * 1000.0) / 1000.0;
    stroke.samples.push_back(s);
  };
  const auto offsetAt = [&](float s) {
    const glm::vec2 t = path.tangent(s);
    const glm::vec2 across{-t.y, t.x};
    // Waves grow in from the root, where the hair is held by the scalp.
    const float ramp = std::min(s / plan.waveRamp, 1.0f);
    const float wave =
        plan.waveAmplitude * ramp * std::sin(2.0f * kPi * s / plan.waveLength + plan.phase);
    const float wobble = 1.2f * ramp * std::sin(s / 37.0f + 2.0f * plan.phase);
    return path.at(s) + (wave + wobble) * across;
  };

  std::size_t nextLoop = 0;
  for (float s = 0.0f; s < total; s += kSampleSpacing) {
    if (nextLoop < loopAt.size() && s >= loopAt[nextLoop]) {
      const float at = loopAt[nextLoop++];
      const glm::vec2 t = path.tangent(at);
      const glm::vec2 side = plan.loopSide * glm::vec2(-t.y, t.x);
      for (const glm::vec2& p : loopPoints(offsetAt(at), t, side, plan.loopRadius, advance))
        emit(p, at / total);
      s = at + 2.0f * kPi * advance;
      continue;
    }
    emit(offsetAt(s), s / total);
  }
  emit(offsetAt(total), 1.0f);
  return stroke;
}

WispPlan planWisp(Region region, Pcg32& rng) {
  // Probabilities of straight and wavy; the rest curl. Curls live where hair hangs free, at the
  // sides and the back; the fringe and the top are mostly smooth with a soft wave.
  struct Mix {
    float straight, wavy;
  };
  const Mix mix = region == Region::Fringe ? Mix{0.55f, 0.45f}
                  : region == Region::Side ? Mix{0.2f, 0.55f}
                  : region == Region::Back ? Mix{0.2f, 0.55f}
                                           : Mix{0.3f, 0.7f};
  WispPlan plan;
  const float pick = rng.uniform();
  plan.shape = pick < mix.straight            ? Shape::Straight
               : pick < mix.straight + mix.wavy ? Shape::Wavy
                                                : Shape::Curled;
  const float profile = rng.uniform();
  plan.pressure = profile < 0.45f   ? PressureProfile::Constant
                  : profile < 0.75f ? PressureProfile::Rising
                                    : PressureProfile::Falling;
  // The fringe is drawn lightly: thin wisps that stay close to the forehead.
  plan.basePressure = region == Region::Fringe ? rng.range(0.3f, 0.4f) : rng.range(0.45f, 0.65f);
  plan.fuzzy = region != Region::Fringe && rng.chance(0.08f);
  plan.phase = rng.range(0.0f, 2.0f * kPi);
  if (plan.shape == Shape::Wavy) {
    const bool fringe = region == Region::Fringe;
    plan.waveAmplitude = fringe ? rng.range(3.0f, 6.0f) : rng.range(7.0f, 13.0f);
    plan.waveLength = fringe ? rng.range(60.0f, 90.0f) : rng.range(70.0f, 110.0f);
    plan.waveRamp = fringe ? 40.0f : 120.0f;
  }
  if (plan.shape == Shape::Curled) {
    plan.loops = 1 + static_cast<int>(rng.next() % 2u);
    plan.loopRadius = rng.range(14.0f, 20.0f);
    plan.loopSide = rng.chance(0.5f) ? 1.0f : -1.0f;
    plan.loopStart = rng.range(0.45f, 0.6f);
  }
  return plan;
}

// Whether capture put the stroke where the hair was meant to go: close to the combed path, never
// far off the head (a rigid stick standing out from a view whose plane points away), the tip
// hanging below the root.
bool capturedAsMeant(const std::vector<glm::vec3>& points, const Head& head,
                     const std::vector<glm::vec3>& path, Region region, Shape shape) {
  const bool curled = shape == Shape::Curled;
  const float maxOff = region == Region::Fringe ? 0.015f : curled ? 0.06f : 0.04f;
  const float maxDeviation = region == Region::Fringe ? 0.015f : curled ? 0.05f : 0.03f;
  const glm::vec3 root = points.front();
  const glm::vec3 tip = points.back();
  if (!(tip.y < root.y - (region == Region::Fringe ? 0.005f : 0.05f))) return false;
  for (const glm::vec3& p : points) {
    float nearest = 1e9f;
    glm::vec3 meant = path.front();
    for (const glm::vec3& q : path) {
      const float d = glm::length(q - p);
      if (d < nearest) {
        nearest = d;
        meant = q;
      }
    }
    // Off the meant path is fine only where the hair is tucked closer to the head (hanging
    // against the neck instead of falling free), and never on the face.
    if (nearest > maxDeviation) {
      const bool onFace = p.z > 0.03f && p.y < 0.05f;
      const bool tucked = head.signedDistance(p) < head.signedDistance(meant) + 0.005f;
      if (nearest > 2.0f * maxDeviation || onFace || !tucked) return false;
    }
    // Hanging below the head the meant path may itself be a few cm from the neck; the captured
    // point may not stand off further than that.
    if (head.signedDistance(p) > std::max(maxOff, head.signedDistance(meant) + 0.015f)) return false;
  }
  // The tip must reach most of the way down the meant path, not stop short of it.
  return glm::length(tip - path.back()) < maxDeviation + (curled ? 0.04f : 0.02f);
}

// The wisps of a hairdo, sketched on the demo's head with its style and capture settings: one entry
// per root of the grid, empty where no view drew the wisp as meant. The random stream at the start
// of each grid cell is recorded into an empty `cellStarts` and replayed from a filled one, so
// another hairdo gets the same roots, strand counts and seeds cell by cell.
std::vector<std::optional<WispDesc>> sketchGrid(const Scene& scene, const Hairdo& hairdo,
                                                std::vector<Pcg32>& cellStarts) {
  std::vector<std::optional<WispDesc>> wisps;
  const std::unique_ptr<Head> head = makeProceduralHead();
  const ScalpPatch patch = ScalpPatch::fit(*head, scene.head.scalp);
  const StrokeCapture capture(*head, patch, scene.style, scene.capture);
  const std::vector<Camera> cameras = sketchCameras();
  constexpr std::size_t kViewsTried = 12;
  constexpr int kRootsTried = 3;
  const float margin = scene.capture.surfaceMargin;

  const bool replay = !cellStarts.empty();
  Pcg32 rng(0x5eed2008u);
  for (int iv = 0; iv < kGridV; ++iv) {
    for (int iu = 0; iu < kGridU; ++iu) {
      if (replay)
        rng = cellStarts[static_cast<std::size_t>(iv * kGridU + iu)];
      else
        cellStarts.push_back(rng);
      const auto strands = static_cast<std::uint32_t>(85u + rng.next() % 36u);
      const std::uint32_t seed = rng.next();
      std::optional<WispDesc> made;
      for (int attempt = 0; attempt < kRootsTried && !made; ++attempt) {
        // Jittered grid, kept off the patch border where the surface folds under; a root no view
        // draws well is moved a little, as an artist would start the stroke elsewhere.
        const float ju = rng.range(-0.4f, 0.4f);
        const float jv = rng.range(-0.4f, 0.4f);
        const glm::vec2 uv{
            std::clamp((static_cast<float>(iu) + 0.5f + ju) / float(kGridU), 0.02f, 0.98f),
            // Rows are closer together toward the forehead, where the hairline shows most.
            std::clamp(std::pow((static_cast<float>(iv) + 0.5f + jv) / float(kGridV), 1.25f),
                       0.02f, 0.98f)};
        const Region region = regionOf(uv);
        // The wisp's own generator: its style does not depend on how many roots were tried before.
        Pcg32 local(seed + static_cast<std::uint32_t>(attempt) * 7919u);
        const WispPlan regionPlan = planWisp(region, local);
        const glm::vec3 root = patch.position(uv);
        const glm::vec3 normal = patch.normal(uv);
        Comb comb = combFor(region, uv, root, local, hairdo);
        // The last try is a shorter layer: a path that wraps less of the head is easier to draw
        // in one view.
        if (attempt == kRootsTried - 1) comb.maxLength = std::min(comb.maxLength, 0.17f);
        const std::vector<glm::vec3> path3 = combedPath(*head, root, normal, comb);
        std::size_t tried = 0;
        for (std::size_t c : rankCameras(cameras, *head, path3, normal)) {
          if (tried == kViewsTried) break;
          const Camera& camera = cameras[c];
          if (!rootVisible(camera, *head, patch, root)) continue;
          ++tried;
          std::vector<glm::vec2> screen;
          screen.reserve(path3.size());
          for (const glm::vec3& q : path3) screen.push_back(camera.project(q));
          Stroke stroke = drawStroke(camera, ScreenPath(std::move(screen)), regionPlan);
          // Predicted first (cheap), then captured for real (ray casts against the mesh).
          std::vector<glm::vec3> predicted{root};
          for (std::size_t k = 2; k < stroke.samples.size(); k += 2)
            predicted.push_back(head->pushOutside(
                liftedPixel(*head, camera, root, stroke.samples[k].screen), margin));
          predicted.push_back(head->pushOutside(
              liftedPixel(*head, camera, root, stroke.samples.back().screen), margin));
          if (!capturedAsMeant(predicted, *head, path3, region, regionPlan.shape)) continue;
          CapturedWisp captured;
          try {
            captured = capture.capture(stroke);
          } catch (const CaptureError&) {
            continue;
          }
          if (regionPlan.loops > 0 && captured.loopCount == 0) continue;
          std::vector<glm::vec3> positions;
          for (const CapturedPoint& p : captured.points) positions.push_back(p.position);
          if (!capturedAsMeant(positions, *head, path3, region, regionPlan.shape)) continue;
          WispDesc wisp;
          wisp.stroke = std::move(stroke);
          wisp.strandCount = strands;
          wisp.seed = seed;
          made = std::move(wisp);
          break;
        }
      }
      wisps.push_back(std::move(made));
    }
  }
  return wisps;
}

std::vector<WispDesc> present(std::vector<std::optional<WispDesc>> grid) {
  std::vector<WispDesc> wisps;
  for (std::optional<WispDesc>& w : grid)
    if (w) wisps.push_back(std::move(*w));
  return wisps;
}

bool sameStroke(const WispDesc& a, const WispDesc& b) {
  if (a.stroke->samples.size() != b.stroke->samples.size()) return false;
  for (std::size_t i = 0; i < a.stroke->samples.size(); ++i)
    if (a.stroke->samples[i].screen != b.stroke->samples[i].screen) return false;
  return a.stroke->camera.eye == b.stroke->camera.eye;
}

// The key that turns the hairdo sketched as `from` into `to` by editing only what changed: wisps
// re-sketched where the stroke differs, removed where `to` has none, added where only `to` has one.
KeyFrameDesc editsBetween(const std::vector<std::optional<WispDesc>>& from, const std::vector<std::optional<WispDesc>>& to,
                          std::uint32_t inbetweens) {
  KeyFrameDesc key;
  key.inbetweens = inbetweens;
  std::uint32_t index = 0; // of the wisp in the previous key
  for (std::size_t cell = 0; cell < from.size(); ++cell) {
    if (from[cell] && to[cell] && !sameStroke(*from[cell], *to[cell])) key.replace.push_back({index, *to[cell]});
    if (from[cell] && !to[cell]) key.remove.push_back(index);
    if (!from[cell] && to[cell]) key.add.push_back(*to[cell]);
    if (from[cell]) ++index;
  }
  return key;
}

Scene demoSceneSettings() {
  Scene scene;
  scene.head.kind = HeadDesc::Kind::Builtin;
  // A 3/4 front view from slightly above, framing the head and the hair to the shoulders.
  scene.render.camera =
      orbitCamera({0.0f, -0.025f, 0.0f}, 0.75f, 30.0f, 10.0f, kWidth, kHeight, kFovY);
  // Pressing harder fans a wisp out more than the default curve does: neighbouring wisps overlap,
  // so no scalp shows between them.
  scene.style.pressureToCloseness = StyleCurve{0.0f, 1.0f, 0.0005f, 0.0021f, 1.0f};

  return scene;
}

} // namespace

Scene makeDemoScene() {
  Scene scene = demoSceneSettings();
  std::vector<Pcg32> cellStarts;
  scene.wisps = present(sketchGrid(scene, Hairdo{}, cellStarts));
  // The animation: the hair rests, a gust drawn across the face from the left blows through it
  // from 0.25 s to 0.75 s, and it settles again.
  scene.physics.enabled = true;
  scene.physics.fieldFalloffCells = 2;
  ForceStrokeDesc gust;
  gust.stroke.camera = scene.render.camera;
  constexpr int kGustSamples = 12;
  for (int i = 0; i < kGustSamples; ++i) {
    const float t = static_cast<float>(i) / static_cast<float>(kGustSamples - 1);
    StrokeSample sample;
    sample.screen = {0.2f * static_cast<float>(kWidth) + t * 0.6f * static_cast<float>(kWidth),
                     0.45f * static_cast<float>(kHeight) + 0.05f * static_cast<float>(kHeight) * std::sin(3.0f * t)};
    sample.pressure = 0.6f;
    sample.time = 0.02 * i;
    gust.stroke.samples.push_back(sample);
  }
  gust.strength = 150.0f;
  gust.startTime = 0.25f;
  gust.duration = 0.5f;
  scene.forceStrokes.push_back(gust);
  return scene;
}

Scene makeDemoKeyFrameScene() {
  Scene scene = demoSceneSettings();
  std::vector<Pcg32> cellStarts;
  const auto shoulder = sketchGrid(scene, Hairdo{}, cellStarts);
  const auto fringeLeft = sketchGrid(scene, Hairdo{true, 0.0f, false}, cellStarts);
  const auto longer = sketchGrid(scene, Hairdo{true, 0.06f, false}, cellStarts);
  scene.wisps = present(shoulder);
  scene.keyFrames.keys.push_back(editsBetween(shoulder, fringeLeft, 11)); // the fringe re-sketched
  scene.keyFrames.keys.push_back(editsBetween(fringeLeft, longer, 15));   // the hair grows
  KeyFrameDesc sweptBack;                                                  // a new hairstyle
  sweptBack.inbetweens = 15;
  sweptBack.wisps = present(sketchGrid(scene, Hairdo{false, 0.0f, true}, cellStarts));
  scene.keyFrames.keys.push_back(std::move(sweptBack));
  scene.keyFrames.dragNoise = 0.004f;
  scene.keyFrames.seed = 2008;
  scene.physics.frameRate = 24.0f; // 45 frames, 1.8 s: half a second to a second per change
  return scene;
}

} // namespace hs::compute
