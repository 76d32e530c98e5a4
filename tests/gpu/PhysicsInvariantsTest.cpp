// Invariants of the whole GPU simulation over many frames (§4.1), not trajectories: the
// pre-stressed rest holds still, roots stay pinned, physical segments keep their length, nothing
// ends inside the head, extreme forces give no NaN, a gust's motion dies away, reruns are
// bit-identical and a curl keeps its helix through a swing. Pass-by-pass agreement with the CPU
// reference is the lockstep tests' job, not this file's.
// Longer than 400 lines because each invariant has its own scene and measurement, side by side.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <vector>

#include <gtest/gtest.h>
#include <glm/glm.hpp>

#include "GpuTest.h"
#include "PhysicsFixtures.h"

namespace hs::test {
namespace {

const compute::Head& builtinHead() {
  static const std::unique_ptr<compute::Head> head = compute::makeProceduralHead();
  return *head;
}

bool finite(glm::vec3 p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

// Every test's scene has the same wisps, head and grids; only physics settings and force strokes
// differ. The head, its distance field and the packed wisps are prepared once (a quarter second
// each time otherwise); a scene's force strokes are lifted afresh into it (the simulation reads
// them when it is made).
struct Prepared {
  compute::Scene scene;
  compute::PreparedScene* prepared;
};

Prepared prepare(compute::Scene scene) {
  static const compute::Scene base = makePhysicsScene(builtinHead());
  static compute::PreparedScene prepared = compute::prepareScene(base, "physics test scene");
  EXPECT_EQ(scene.physics.distanceResolution, base.physics.distanceResolution);
  EXPECT_EQ(scene.physics.fieldResolution, base.physics.fieldResolution);
  EXPECT_EQ(scene.wisps.size(), base.wisps.size());
  prepared.forceSegments = compute::liftForceStrokes(scene.forceStrokes, *prepared.head, prepared.forceGrid);
  return {std::move(scene), &prepared};
}

compute::Scene steadyWindScene(float strength = 300.0f) {
  compute::Scene scene = makePhysicsScene(builtinHead());
  scene.forceStrokes.push_back(acrossTheHead(scene, builtinHead(), strength, 0.0f));
  scene.physics.fieldFalloffCells = 2;
  return scene;
}

compute::Scene gustScene(float seconds = 0.2f, float strength = 300.0f) {
  compute::Scene scene = makePhysicsScene(builtinHead());
  scene.forceStrokes.push_back(acrossTheHead(scene, builtinHead(), strength, seconds));
  scene.physics.fieldFalloffCells = 2;
  return scene;
}

// Largest distance of any mass from where the model put it at rest, and which mass.
struct Drift {
  float distance = 0.0f;
  std::size_t mass = 0;
};

Drift maxDrift(const std::vector<gpu::MassGpu>& masses, const compute::PhysicsModel& model) {
  Drift drift;
  for (std::size_t i = 0; i < masses.size(); ++i) {
    const float d = glm::length(glm::vec3(masses[i].position) - glm::vec3(model.masses[i].position));
    if (d > drift.distance) drift = {d, i};
  }
  return drift;
}

std::size_t wispOf(const compute::HairLayout& layout, std::size_t mass) {
  for (std::size_t w = 0; w < layout.wisps.size(); ++w)
    if (mass < layout.wisps[w].firstControlPoint + layout.wisps[w].controlPointCount) return w;
  return layout.wisps.size();
}

double kineticProxy(const std::vector<gpu::MassGpu>& masses) {
  double sum = 0.0;
  for (const gpu::MassGpu& m : masses) {
    const glm::vec3 v = glm::vec3(m.position) - glm::vec3(m.previous);
    sum += static_cast<double>(glm::dot(v, v));
  }
  return sum;
}

// 250 frames (1,000 steps) of the steady wind (strength 300, falloff 2 cells), run once for the
// three tests that look at it: masses and render points after frame 0 and after every 5th frame.
// Validation messages of the run count against the test that ran it first.
struct WindRun {
  compute::Scene scene;
  std::vector<gpu::MassRestGpu> rest;
  std::vector<gpu::MassGpu> restMasses;
  std::vector<std::uint32_t> framesDone;
  std::vector<std::vector<gpu::MassGpu>> masses;
  std::vector<std::vector<glm::vec4>> renderPoints;
};

const WindRun& windRun(engine::Context& context) {
  static std::unique_ptr<WindRun> run;
  if (run) return *run;
  const Prepared p = prepare(steadyWindScene());
  EXPECT_FALSE(p.prepared->forceSegments.empty());
  PhysicsRig rig(context, *p.prepared, p.scene);
  auto result = std::make_unique<WindRun>();
  result->scene = p.scene;
  result->rest = rig.simulation().model().rest;
  result->restMasses = rig.simulation().model().masses;
  while (rig.frame() < 250) { // 1,000 sub-steps
    rig.advance(rig.frame() == 0 ? 1 : rig.frame() == 1 ? 4 : 5);
    result->framesDone.push_back(rig.frame());
    result->masses.push_back(rig.masses());
    result->renderPoints.push_back(rig.renderPoints());
  }
  run = std::move(result);
  return *run;
}

class PhysicsInvariants : public GpuTest {};

TEST_F(PhysicsInvariants, AtRestNothingMoves) {
  const Prepared p = prepare(makePhysicsScene(builtinHead()));
  PhysicsRig rig(context(), *p.prepared, p.scene);
  const compute::PhysicsModel& model = rig.simulation().model();
  Drift worst;
  std::uint32_t worstFrame = 0;
  while (rig.frame() < 250) { // 1,000 sub-steps
    rig.advance(5);
    const Drift drift = maxDrift(rig.masses(), model);
    if (drift.distance > worst.distance) worst = drift, worstFrame = rig.frame();
    EXPECT_LE(drift.distance, 0.001f) << "after frame " << rig.frame() << ": mass " << drift.mass << " (wisp "
                                      << wispOf(p.prepared->layout, drift.mass) << ")";
  }
  const Drift last = maxDrift(rig.masses(), model);
  std::printf("[ measured ] at rest, 250 frames: largest mass drift %.3g m (mass %zu, wisp %zu, after frame %u), "
              "%.3g m after frame 250\n",
              static_cast<double>(worst.distance), worst.mass, wispOf(p.prepared->layout, worst.mass), worstFrame,
              static_cast<double>(last.distance));
}

TEST_F(PhysicsInvariants, RootsStayPinned) {
  const WindRun& run = windRun(context());
  const compute::HairLayout& layout = prepare(run.scene).prepared->layout;
  const std::vector<glm::vec4>& firstRender = run.renderPoints.front();
  float massMoved = 0.0f;
  float rootMoved = 0.0f;
  float swing = 0.0f;
  for (std::size_t f = 0; f < run.masses.size(); ++f) {
    const auto& masses = run.masses[f];
    const auto& render = run.renderPoints[f];
    for (std::size_t i = 0; i < masses.size(); ++i)
      swing = std::max(swing, glm::length(glm::vec3(masses[i].position) - glm::vec3(run.restMasses[i].position)));
    for (const gpu::WispGpu& w : layout.wisps) {
      const std::uint32_t i = w.firstControlPoint;
      massMoved = std::max(massMoved, glm::length(glm::vec3(masses[i].position) - glm::vec3(run.restMasses[i].position)));
    }
    for (const gpu::StrandGpu& s : layout.strands) {
      const std::uint32_t i = s.firstRenderPoint;
      rootMoved = std::max(rootMoved, glm::length(glm::vec3(render[i]) - glm::vec3(firstRender[i])));
    }
  }
  std::printf("[ measured ] steady wind 300, 250 frames: root masses moved %.3g m, strand roots moved %.3g m, "
              "largest mass swing %.3g m\n",
              static_cast<double>(massMoved), static_cast<double>(rootMoved), static_cast<double>(swing));
  EXPECT_EQ(massMoved, 0.0f);
  EXPECT_EQ(rootMoved, 0.0f);
  EXPECT_GT(swing, 0.02f) << "the wind must blow the hair for the test to mean anything";
}

TEST_F(PhysicsInvariants, LengthsHoldWithin1Percent) {
  const WindRun& run = windRun(context());
  const compute::HairLayout& layout = prepare(run.scene).prepared->layout;
  float worst = 0.0f;
  std::size_t segments = 0;
  for (std::size_t f = 0; f < run.masses.size(); ++f) {
    const auto& masses = run.masses[f];
    for (std::size_t w = 0; w < layout.wisps.size(); ++w) {
      const gpu::WispGpu& g = layout.wisps[w];
      for (std::uint32_t j = 1; j < g.controlPointCount; ++j) {
        const std::uint32_t i = g.firstControlPoint + j;
        const float restLength = run.rest[i].target.w;
        if (restLength <= 0.0f) continue;
        const float length = glm::length(glm::vec3(masses[i].position) - glm::vec3(masses[i - 1].position));
        const float error = std::abs(length - restLength) / restLength;
        worst = std::max(worst, error);
        ++segments;
        EXPECT_LE(error, 0.01f) << "wisp " << w << " segment " << j << " after frame " << run.framesDone[f]
                                << ": length " << length << ", rest " << restLength;
      }
    }
  }
  ASSERT_GT(segments, 0u);
  std::printf("[ measured ] steady wind 300, 250 frames: largest relative segment length error %.3g\n",
              static_cast<double>(worst));
}

TEST_F(PhysicsInvariants, NothingInsideTheHead) {
  const WindRun& run = windRun(context());
  const Prepared p = prepare(run.scene);
  const compute::HeadDistanceField& field = *p.prepared->distance;
  const compute::HairLayout& layout = p.prepared->layout;
  std::vector<bool> isRootPoint(run.renderPoints.front().size(), false);
  for (const gpu::StrandGpu& s : layout.strands) isRootPoint[s.firstRenderPoint] = true;
  std::vector<bool> isRootMass(run.masses.front().size(), false);
  for (const gpu::WispGpu& w : layout.wisps) isRootMass[w.firstControlPoint] = true;
  float minRootMass = std::numeric_limits<float>::max();
  float minMass = std::numeric_limits<float>::max();
  float minRender = std::numeric_limits<float>::max();
  for (std::size_t f = 1; f < run.masses.size(); ++f) {
    const auto& masses = run.masses[f];
    for (std::size_t i = 0; i < masses.size(); ++i) {
      const float d = field.distance(glm::vec3(masses[i].position));
      float& smallest = isRootMass[i] ? minRootMass : minMass;
      smallest = std::min(smallest, d);
      EXPECT_GE(d, -1e-4f) << "mass " << i << " after frame " << run.framesDone[f];
    }
    const auto& render = run.renderPoints[f];
    for (std::size_t i = 0; i < render.size(); ++i) {
      if (isRootPoint[i]) continue;
      const float d = field.distance(glm::vec3(render[i]));
      minRender = std::min(minRender, d);
      EXPECT_GE(d, -1e-4f) << "render point " << i << " after frame " << run.framesDone[f];
    }
  }
  std::printf("[ measured ] steady wind 300, 250 frames: smallest head distance of a mass %.3g m (roots %.3g m), "
              "of a render point %.3g m (margin %.3g m)\n",
              static_cast<double>(minMass), static_cast<double>(minRootMass), static_cast<double>(minRender),
              static_cast<double>(run.scene.physics.collisionMargin));
}

TEST_F(PhysicsInvariants, NoNaNUnderExtremeForces) {
  struct Case {
    const char* name;
    compute::Scene scene;
  };
  std::vector<Case> cases;
  {
    compute::Scene scene = makePhysicsScene(builtinHead());
    scene.physics.gravity = {0.0f, -9810.0f, 0.0f};
    cases.push_back({"gravity 1000 g", std::move(scene)});
  }
  cases.push_back({"wind 1e5", steadyWindScene(1e5f)});
  {
    compute::Scene scene = steadyWindScene();
    scene.physics.frameRate = 5.0f;
    scene.physics.subSteps = 1;
    cases.push_back({"5 frames/s, 1 sub-step, wind 300", std::move(scene)});
  }
  for (Case& c : cases) {
    SCOPED_TRACE(c.name);
    const Prepared p = prepare(std::move(c.scene));
    PhysicsRig rig(context(), *p.prepared, p.scene);
    rig.advance(60);
    const glm::vec3 center = builtinHead().skull().center;
    float farthest = 0.0f;
    std::size_t bad = 0;
    for (const gpu::MassGpu& m : rig.masses()) {
      const glm::vec3 x(m.position);
      if (!finite(x) || !finite(glm::vec3(m.previous))) ++bad;
      farthest = std::max(farthest, glm::length(x - center));
    }
    for (const glm::vec4& r : rig.renderPoints()) {
      if (!finite(glm::vec3(r)) || !std::isfinite(r.w)) ++bad;
      farthest = std::max(farthest, glm::length(glm::vec3(r) - center));
    }
    std::printf("[ measured ] %s, 60 frames: %zu non-finite values, farthest point %.3g m from the skull centre\n",
                c.name, bad, static_cast<double>(farthest));
    EXPECT_EQ(bad, 0u);
    EXPECT_LT(farthest, 10.0f);
  }
}

TEST_F(PhysicsInvariants, EnergyDecaysWithoutForcing) {
  const Prepared p = prepare(gustScene(0.2f));
  PhysicsRig rig(context(), *p.prepared, p.scene);
  // The gust's field is zero from t = 0.2 s: frame 12 at 60 frames/s.
  const auto gustEnd = static_cast<std::uint32_t>(std::ceil(0.2f * p.scene.physics.frameRate));
  rig.advance(gustEnd + 1);
  // Kinetic energy alone rises while the pushed hair springs back (potential turns into motion),
  // so the invariant is on its envelope: the peak of each 10-frame window after the gust never
  // grows, and 80 frames later the motion has died out.
  constexpr std::uint32_t kWindow = 10;
  constexpr std::uint32_t kWindows = 8;
  std::vector<double> peaks;
  for (std::uint32_t w = 0; w < kWindows; ++w) {
    double peak = 0.0;
    for (std::uint32_t f = 0; f < kWindow; ++f) {
      rig.advance(1);
      peak = std::max(peak, kineticProxy(rig.masses()));
    }
    peaks.push_back(peak);
  }
  ASSERT_GT(peaks.front(), 0.0) << "the gust must set the hair moving";
  for (std::size_t w = 1; w < peaks.size(); ++w)
    EXPECT_LE(peaks[w], 1.1 * peaks[w - 1]) << "window " << w << ": peak " << peaks[w] << " after " << peaks[w - 1];
  std::printf("[ measured ] gust 0.2 s, strength 300: kinetic peak %.3g in the first 10 frames after it, %.3g in "
              "frames 70-80 (ratio %.3g)\n",
              peaks.front(), peaks.back(), peaks.back() / peaks.front());
  EXPECT_LT(peaks.back(), 0.01 * peaks.front());
}

TEST_F(PhysicsInvariants, RerunIsBitIdentical) {
  struct Result {
    std::vector<gpu::MassGpu> masses;
    std::vector<glm::vec4> render;
  };
  auto run = [&] {
    const compute::Scene scene = gustScene(0.5f);
    compute::PreparedScene prepared = compute::prepareScene(scene, "physics test scene");
    PhysicsRig rig(context(), prepared, scene);
    rig.advance(30);
    rig.advance(30);
    return Result{rig.masses(), rig.renderPoints()};
  };
  const Result a = run();
  const Result b = run();
  ASSERT_EQ(a.masses.size(), b.masses.size());
  ASSERT_EQ(a.render.size(), b.render.size());
  EXPECT_EQ(std::memcmp(a.masses.data(), b.masses.data(), a.masses.size() * sizeof(gpu::MassGpu)), 0);
  EXPECT_EQ(std::memcmp(a.render.data(), b.render.data(), a.render.size() * sizeof(glm::vec4)), 0);
}

// Helix of the curl part of a wisp (control points 1 .. kHelixPoints): the axis runs along the chord
// from the curl's first to its last point (both at the same phase, whole turns apart) through the
// mean of one sample per phase step over whole turns; radius = mean distance from the axis, pitch =
// axial advance per turn.
struct HelixFit {
  float radius;
  float pitch;
};

HelixFit fitHelix(const std::vector<glm::vec3>& curl) {
  const glm::vec3 first = curl.front();
  const glm::vec3 last = curl.back();
  const glm::vec3 axis = glm::normalize(last - first);
  glm::vec3 center(0.0f);
  for (std::size_t k = 0; k + 1 < curl.size(); ++k) center += curl[k];
  center /= static_cast<float>(curl.size() - 1);
  float radius = 0.0f;
  for (const glm::vec3& q : curl) {
    const glm::vec3 d = q - center;
    radius += glm::length(d - glm::dot(d, axis) * axis);
  }
  radius /= static_cast<float>(curl.size());
  return {radius, glm::dot(last - first, axis) / static_cast<float>(kHelixTurns)};
}

TEST_F(PhysicsInvariants, HelixSurvivesASwing) {
  const Prepared p = prepare(gustScene(0.2f));
  PhysicsRig rig(context(), *p.prepared, p.scene);
  const compute::HairLayout& layout = p.prepared->layout;
  std::vector<std::size_t> curls;
  for (std::size_t w = 0; w < physicsWispPlans().size(); ++w)
    if (physicsWispPlans()[w].helix) curls.push_back(w);
  ASSERT_EQ(layout.wisps.size(), physicsWispPlans().size());

  auto curlOf = [&](const std::vector<gpu::ControlPointGpu>& points, std::size_t w) {
    std::vector<glm::vec3> curl;
    for (std::uint32_t k = 1; k <= kHelixPoints; ++k)
      curl.emplace_back(points[layout.wisps[w].firstControlPoint + k].position);
    return curl;
  };
  std::vector<HelixFit> rest;
  for (std::size_t w : curls) {
    std::vector<glm::vec3> curl;
    for (std::uint32_t k = 1; k <= kHelixPoints; ++k) curl.push_back(p.prepared->wisps[w].points[k].position);
    rest.push_back(fitHelix(curl));
    EXPECT_NEAR(rest.back().radius, kHelixRadius, 0.05f * kHelixRadius) << "wisp " << w << ": the sketch itself";
    EXPECT_NEAR(rest.back().pitch, kHelixPitch, 0.05f * kHelixPitch) << "wisp " << w << ": the sketch itself";
  }

  const auto gustEnd = static_cast<std::uint32_t>(std::ceil(0.2f * p.scene.physics.frameRate));
  const std::uint32_t lastFrame = gustEnd + 60;
  std::vector<float> swing(curls.size(), 0.0f), swingRadius(curls.size()), swingPitch(curls.size());
  std::vector<float> worstRadius(curls.size(), 0.0f), worstPitch(curls.size(), 0.0f);
  std::vector<gpu::ControlPointGpu> points;
  while (rig.frame() < lastFrame) {
    rig.advance(2);
    points = rig.controlPoints();
    for (std::size_t c = 0; c < curls.size(); ++c) {
      const std::size_t w = curls[c];
      const HelixFit fit = fitHelix(curlOf(points, w));
      const float radiusError = fit.radius / rest[c].radius - 1.0f;
      const float pitchError = fit.pitch / rest[c].pitch - 1.0f;
      worstRadius[c] = std::max(worstRadius[c], std::abs(radiusError));
      worstPitch[c] = std::max(worstPitch[c], std::abs(pitchError));
      const std::uint32_t tip = layout.wisps[w].firstControlPoint + layout.wisps[w].controlPointCount - 1;
      const float moved = glm::length(glm::vec3(points[tip].position) - glm::vec3(layout.controlPoints[tip].position));
      if (moved > swing[c]) {
        swing[c] = moved;
        swingRadius[c] = radiusError;
        swingPitch[c] = pitchError;
      }
    }
  }
  for (std::size_t c = 0; c < curls.size(); ++c) {
    const std::size_t w = curls[c];
    const HelixFit fit = fitHelix(curlOf(points, w));
    std::printf("[ measured ] curl wisp %zu: rest radius %.4f pitch %.4f; widest swing %.3g m (radius %+.2f%%, "
                "pitch %+.2f%% then); worst over the run radius %.2f%% pitch %.2f%%; frame %u radius %+.2f%% "
                "pitch %+.2f%%\n",
                w, static_cast<double>(rest[c].radius), static_cast<double>(rest[c].pitch),
                static_cast<double>(swing[c]), 100.0 * static_cast<double>(swingRadius[c]),
                100.0 * static_cast<double>(swingPitch[c]), 100.0 * static_cast<double>(worstRadius[c]),
                100.0 * static_cast<double>(worstPitch[c]), lastFrame,
                100.0 * static_cast<double>(fit.radius / rest[c].radius - 1.0f),
                100.0 * static_cast<double>(fit.pitch / rest[c].pitch - 1.0f));
    EXPECT_NEAR(fit.radius, rest[c].radius, 0.05f * rest[c].radius) << "wisp " << w;
    EXPECT_NEAR(fit.pitch, rest[c].pitch, 0.05f * rest[c].pitch) << "wisp " << w;
  }
  float widest = 0.0f;
  for (float s : swing) widest = std::max(widest, s);
  EXPECT_GT(widest, 0.01f) << "the gust must swing a curl for the test to mean anything";
}

} // namespace
} // namespace hs::test
