// The demo hairstyle is generated the way an artist would draw it, not stored: for each root on a
// jittered grid over the scalp patch, a "combed" 3D path (leaving the scalp, lying on the head,
// then falling with gravity) says where the hair should go; the stroke is that path as seen from
// the orbit camera that shows it best, redrawn on the screen with waves or loops, pressure and tilt.
// Only the 2D strokes and their cameras end up in the scene, so capture decides the 3D shape.
#include "DemoScene.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <numbers>
#include <optional>

#include "Head.h"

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
constexpr int kGridU = 10; // roots across, ear to ear
constexpr int kGridV = 8;  // roots along, forehead to nape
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
  if (uv.y > 0.62f) return Region::Back;
  if (lateral > 0.3f) return Region::Side;
  if (uv.y < 0.2f) return Region::Fringe;
  return Region::Top;
}

// Where the hair is combed to at its root; the path then lies on the head and gravity takes over.
glm::vec3 flowOf(Region region, glm::vec3 root) {
  const float side = root.x < 0.0f ? -1.0f : 1.0f;
  switch (region) {
  case Region::Fringe: return {1.0f, -0.15f, 0.25f}; // swept across the forehead to the right
  case Region::Top: return {root.x * 4.0f, 0.0f, -1.0f};
  case Region::Side: return {side * 0.25f, -1.0f, -0.25f};
  case Region::Back: return {root.x * 3.0f, -1.0f, -0.3f};
  }
  return {0.0f, -1.0f, 0.0f};
}

// A strand combed from the root along `flow`: it leaves the scalp at a shallow angle, lies on the
// head (never closer than `kLift`, never heading into it) and bends under gravity more and more
// toward the tip, so it falls straight down once it is past the head.
std::vector<glm::vec3> combedPath(const Head& head, glm::vec3 root, glm::vec3 normal,
                                  glm::vec3 flow, float length) {
  constexpr float kStep = 0.004f;
  constexpr float kLift = 0.005f;
  glm::vec3 dir = glm::normalize(flow - normal * glm::dot(flow, normal) + 0.15f * normal);
  std::vector<glm::vec3> path{root};
  glm::vec3 q = root;
  for (float s = kStep; s <= length; s += kStep) {
    const float w = s / length;
    dir = glm::normalize(dir + glm::vec3(0.0f, -1.0f, 0.0f) * (0.03f + 0.25f * w));
    q = head.pushOutside(q + dir * kStep, kLift);
    // Pushing out must not send the strand off into the air: only the part of the direction
    // that heads into the head is removed.
    const glm::vec3 g = head.gradient(q);
    const float inward = glm::dot(dir, g);
    if (inward < 0.0f) dir = glm::normalize(dir - inward * g);
    path.push_back(q);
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

// Where capture will put a path point drawn in `camera`: on the plane through the root facing the
// camera, or on the head's visible surface where that is in front of the plane. The head surface
// is found by sphere tracing the signed distance (capture ray casts the mesh; the two agree to
// about the mesh resolution, plenty for choosing a view).
glm::vec3 liftedPoint(const Head& head, const Camera& camera, glm::vec3 root, glm::vec3 q) {
  const Ray ray = camera.rayThroughPixel(camera.project(q));
  const glm::vec3 forward = camera.forward();
  const float tPlane = glm::dot(root - ray.origin, forward) / glm::dot(ray.direction, forward);
  const glm::vec3 onPlane = ray.origin + tPlane * ray.direction;
  if (head.signedDistance(onPlane) >= 0.0f) return onPlane;
  float t = 0.0f;
  for (int i = 0; i < 64 && t < tPlane; ++i) {
    const float d = head.signedDistance(ray.origin + t * ray.direction);
    if (d < 1e-4f) break;
    t += d;
  }
  return ray.origin + std::min(t, tPlane) * ray.direction;
}

// The camera an artist would draw this wisp in: the root faces it, it sees the root on the patch
// (not hidden behind the head), and capture's lifting (onto the plane through the root facing the
// camera, or the visible head) puts the stroke back close to the path that was meant.
std::optional<Camera> chooseCamera(const std::vector<Camera>& cameras, const Head& head,
                                   const ScalpPatch& patch, const std::vector<glm::vec3>& path,
                                   glm::vec3 normal) {
  const glm::vec3 root = path.front();
  struct Candidate {
    float deviation; // mean distance between the meant path and where capture will put it
    std::size_t camera;
  };
  std::vector<Candidate> candidates;
  for (std::size_t c = 0; c < cameras.size(); ++c) {
    const Camera& camera = cameras[c];
    const float facing = glm::dot(normal, glm::normalize(camera.eye - root));
    if (facing < 0.3f) continue;
    bool framed = true;
    float deviation = 0.0f;
    for (const glm::vec3& q : path) {
      framed = framed && insideFrame(camera.project(q));
      deviation += glm::length(liftedPoint(head, camera, root, q) - q);
    }
    if (!framed) continue;
    candidates.push_back({deviation / static_cast<float>(path.size()), c});
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.deviation < b.deviation; });
  for (const Candidate& candidate : candidates) {
    const Camera& camera = cameras[candidate.camera];
    const Ray ray = camera.rayThroughPixel(tabletPixel(camera.project(root)));
    const auto hit = patch.raycast(ray.origin, ray.direction);
    if (!hit || glm::length(hit->position - root) > 0.002f) continue;
    const auto headHit = head.mesh().raycast(ray.origin, ray.direction);
    if (headHit && hit->t > headHit->t) continue; // capture would call this root hidden
    return camera;
  }
  return std::nullopt;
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
  float phase = 0.0f;
  int loops = 0;
  float loopRadius = 22.0f; // pixels
  float loopSide = 1.0f;    // which side of the stroke the loops turn to
};

float pressureAt(const WispPlan& plan, float w) {
  const float wobble = 0.02f * std::sin(9.0f * w + plan.phase);
  float p = plan.basePressure;
  if (plan.pressure == PressureProfile::Rising) p = 0.25f + 0.6f * w; // the wisp fans out
  if (plan.pressure == PressureProfile::Falling) p = 0.85f - 0.55f * w;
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
    loopAt.push_back(total * (0.3f + 0.55f * (static_cast<float>(k) + 0.5f) / float(plan.loops)));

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
      // The pen leans over more toward the tip: 30-50 degrees from vertical.
      s.tiltX = std::round(32.0f + 14.0f * w);
      s.tiltY = std::round(10.0f + 3.0f * std::sin(5.0f * w + plan.phase));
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
    const float ramp = std::min(s / 60.0f, 1.0f);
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
  // Probabilities of straight and wavy; the rest curl. Curls live where hair hangs free.
  struct Mix {
    float straight, wavy;
  };
  const Mix mix = region == Region::Fringe ? Mix{0.6f, 0.4f}
                  : region == Region::Side ? Mix{0.35f, 0.4f}
                  : region == Region::Back ? Mix{0.3f, 0.35f}
                                           : Mix{0.5f, 0.4f};
  const float straight = mix.straight;
  const float wavy = mix.wavy;
  WispPlan plan;
  const float pick = rng.uniform();
  plan.shape = pick < straight          ? Shape::Straight
               : pick < straight + wavy ? Shape::Wavy
                                        : Shape::Curled;
  const float profile = rng.uniform();
  plan.pressure = profile < 0.45f   ? PressureProfile::Constant
                  : profile < 0.75f ? PressureProfile::Rising
                                    : PressureProfile::Falling;
  plan.basePressure = rng.range(0.35f, 0.65f);
  plan.fuzzy = rng.chance(0.15f);
  plan.phase = rng.range(0.0f, 2.0f * kPi);
  if (plan.shape == Shape::Wavy) {
    plan.waveAmplitude = rng.range(8.0f, 16.0f);
    plan.waveLength = rng.range(60.0f, 110.0f);
  }
  if (plan.shape == Shape::Curled) {
    plan.loops = 1 + static_cast<int>(rng.next() % 3u);
    plan.loopRadius = rng.range(18.0f, 28.0f);
    plan.loopSide = rng.chance(0.5f) ? 1.0f : -1.0f;
  }
  return plan;
}

float lengthFor(Region region, Pcg32& rng) {
  switch (region) {
  case Region::Fringe: return rng.range(0.15f, 0.17f);
  case Region::Top: return rng.range(0.22f, 0.30f);
  case Region::Side: return rng.range(0.17f, 0.26f);
  case Region::Back: return rng.range(0.20f, 0.30f);
  }
  return 0.2f;
}

} // namespace

Scene makeDemoScene() {
  Scene scene;
  scene.head.kind = HeadDesc::Kind::Builtin;
  // A 3/4 front view from slightly above: the fringe, the top and one side all show.
  scene.render.camera =
      orbitCamera({0.0f, -0.03f, 0.0f}, 0.8f, 35.0f, 12.0f, kWidth, kHeight, kFovY);

  const std::unique_ptr<Head> head = makeProceduralHead();
  const ScalpPatch patch = ScalpPatch::fit(*head, scene.head.scalp);
  const std::vector<Camera> cameras = sketchCameras();

  Pcg32 rng(0x5eed2008u);
  for (int iv = 0; iv < kGridV; ++iv) {
    for (int iu = 0; iu < kGridU; ++iu) {
      // Jittered grid, kept off the patch border where the surface folds under.
      const float ju = rng.range(-0.35f, 0.35f);
      const float jv = rng.range(-0.35f, 0.35f);
      const glm::vec2 uv{
          std::clamp((static_cast<float>(iu) + 0.5f + ju) / float(kGridU), 0.03f, 0.97f),
          std::clamp((static_cast<float>(iv) + 0.5f + jv) / float(kGridV), 0.03f, 0.97f)};
      const Region region = regionOf(uv);
      const WispPlan plan = planWisp(region, rng);
      const float length = lengthFor(region, rng);
      const auto strands = static_cast<std::uint32_t>(80u + rng.next() % 51u);
      const std::uint32_t seed = rng.next();

      const glm::vec3 root = patch.position(uv);
      const glm::vec3 normal = patch.normal(uv);
      const std::vector<glm::vec3> path3 =
          combedPath(*head, root, normal, flowOf(region, root), length);
      const std::optional<Camera> camera = chooseCamera(cameras, *head, patch, path3, normal);
      if (!camera) continue; // no view shows this root well; an artist would skip it too

      std::vector<glm::vec2> screen;
      screen.reserve(path3.size());
      for (const glm::vec3& q : path3) screen.push_back(camera->project(q));
      WispDesc wisp;
      wisp.stroke = drawStroke(*camera, ScreenPath(std::move(screen)), plan);
      wisp.strandCount = strands;
      wisp.seed = seed;
      scene.wisps.push_back(std::move(wisp));
    }
  }
  return scene;
}

} // namespace hs::compute
