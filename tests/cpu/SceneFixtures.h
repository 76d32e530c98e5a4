// Shared by the scene-file tests: exact comparisons of scenes (the format promises bit-identical
// floats), a sample scene using every field, and helpers that return the message a bad scene text
// is refused with.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "Scene.h"
#include "SceneFile.h"

namespace hs::compute::scene_test {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

// Field by field, exact: the file format promises bit-identical floats.
inline void expectSameCamera(const Camera& a, const Camera& b, const std::string& where) {
  SCOPED_TRACE(where);
  EXPECT_EQ(a.eye, b.eye);
  EXPECT_EQ(a.target, b.target);
  EXPECT_EQ(a.up, b.up);
  EXPECT_EQ(a.fovYDegrees, b.fovYDegrees);
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  EXPECT_EQ(a.nearPlane, b.nearPlane);
  EXPECT_EQ(a.farPlane, b.farPlane);
}

inline void expectSameCurve(const StyleCurve& a, const StyleCurve& b) {
  EXPECT_EQ(a.inputMin, b.inputMin);
  EXPECT_EQ(a.inputMax, b.inputMax);
  EXPECT_EQ(a.outputMin, b.outputMin);
  EXPECT_EQ(a.outputMax, b.outputMax);
  EXPECT_EQ(a.gamma, b.gamma);
}

inline void expectSameStroke(const Stroke& a, const Stroke& b) {
  expectSameCamera(a.camera, b.camera, "stroke.camera");
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t j = 0; j < a.samples.size(); ++j) {
    const StrokeSample& sa = a.samples[j];
    const StrokeSample& sb = b.samples[j];
    EXPECT_EQ(sa.screen, sb.screen) << "sample " << j;
    EXPECT_EQ(sa.pressure, sb.pressure) << "sample " << j;
    EXPECT_EQ(sa.tiltX, sb.tiltX) << "sample " << j;
    EXPECT_EQ(sa.tiltY, sb.tiltY) << "sample " << j;
    EXPECT_EQ(sa.time, sb.time) << "sample " << j;
  }
}

inline void expectSamePhysics(const PhysicsDesc& a, const PhysicsDesc& b) {
  EXPECT_EQ(a.enabled, b.enabled);
  EXPECT_EQ(a.gravity, b.gravity);
  EXPECT_EQ(a.frameRate, b.frameRate);
  EXPECT_EQ(a.subSteps, b.subSteps);
  EXPECT_EQ(a.lengthIterations, b.lengthIterations);
  EXPECT_EQ(a.damping, b.damping);
  EXPECT_EQ(a.rootStiffness, b.rootStiffness);
  EXPECT_EQ(a.bendStiffness, b.bendStiffness);
  EXPECT_EQ(a.shapeStiffness, b.shapeStiffness);
  EXPECT_EQ(a.collisionMargin, b.collisionMargin);
  EXPECT_EQ(a.friction, b.friction);
  EXPECT_EQ(a.fieldResolution, b.fieldResolution);
  EXPECT_EQ(a.fieldFalloffCells, b.fieldFalloffCells);
  EXPECT_EQ(a.distanceResolution, b.distanceResolution);
  EXPECT_EQ(a.fullStrands, b.fullStrands);
}

inline void expectSameScene(const Scene& a, const Scene& b) {
  EXPECT_EQ(a.version, b.version);
  EXPECT_EQ(a.head.kind, b.head.kind);
  EXPECT_EQ(a.head.path, b.head.path);
  EXPECT_EQ(a.head.scale, b.head.scale);
  EXPECT_EQ(a.head.scalp.lateralDegrees, b.head.scalp.lateralDegrees);
  EXPECT_EQ(a.head.scalp.sagittalDegrees, b.head.scalp.sagittalDegrees);
  EXPECT_EQ(a.head.scalp.backTiltDegrees, b.head.scalp.backTiltDegrees);
  EXPECT_EQ(a.head.scalp.lift, b.head.scalp.lift);
  expectSameCurve(a.style.pressureToCloseness, b.style.pressureToCloseness);
  expectSameCurve(a.style.tiltToFuzziness, b.style.tiltToFuzziness);
  EXPECT_EQ(a.capture.pointSpacingPixels, b.capture.pointSpacingPixels);
  EXPECT_EQ(a.capture.surfaceMargin, b.capture.surfaceMargin);
  EXPECT_EQ(a.capture.maxControlPoints, b.capture.maxControlPoints);
  EXPECT_EQ(a.capture.loops.minConvexity, b.capture.loops.minConvexity);
  EXPECT_EQ(a.capture.loops.minPoints, b.capture.loops.minPoints);
  EXPECT_EQ(a.capture.helixPitchFactor, b.capture.helixPitchFactor);
  EXPECT_EQ(a.fuzzinessRadius, b.fuzzinessRadius);
  EXPECT_EQ(a.spiralStepDegrees, b.spiralStepDegrees);
  expectSameCamera(a.render.camera, b.render.camera, "render.camera");
  EXPECT_EQ(a.render.rootColor, b.render.rootColor);
  EXPECT_EQ(a.render.tipColor, b.render.tipColor);
  EXPECT_EQ(a.render.skinColor, b.render.skinColor);
  EXPECT_EQ(a.render.background, b.render.background);
  EXPECT_EQ(a.render.samplesPerSegment, b.render.samplesPerSegment);

  ASSERT_EQ(a.wisps.size(), b.wisps.size());
  for (std::size_t i = 0; i < a.wisps.size(); ++i) {
    SCOPED_TRACE("wisp " + std::to_string(i));
    const WispDesc& wa = a.wisps[i];
    const WispDesc& wb = b.wisps[i];
    EXPECT_EQ(wa.strandCount, wb.strandCount);
    EXPECT_EQ(wa.thicknessRoot, wb.thicknessRoot);
    EXPECT_EQ(wa.thicknessTip, wb.thicknessTip);
    EXPECT_EQ(wa.thicknessJitter, wb.thicknessJitter);
    EXPECT_EQ(wa.seed, wb.seed);
    EXPECT_EQ(wa.rootUV, wb.rootUV);
    ASSERT_EQ(wa.stroke.has_value(), wb.stroke.has_value());
    if (wa.stroke) {
      expectSameCamera(wa.stroke->camera, wb.stroke->camera, "stroke.camera");
      ASSERT_EQ(wa.stroke->samples.size(), wb.stroke->samples.size());
      for (std::size_t j = 0; j < wa.stroke->samples.size(); ++j) {
        const StrokeSample& sa = wa.stroke->samples[j];
        const StrokeSample& sb = wb.stroke->samples[j];
        EXPECT_EQ(sa.screen, sb.screen) << "sample " << j;
        EXPECT_EQ(sa.pressure, sb.pressure) << "sample " << j;
        EXPECT_EQ(sa.tiltX, sb.tiltX) << "sample " << j;
        EXPECT_EQ(sa.tiltY, sb.tiltY) << "sample " << j;
        EXPECT_EQ(sa.time, sb.time) << "sample " << j;
      }
    }
    ASSERT_EQ(wa.controlPoints.size(), wb.controlPoints.size());
    for (std::size_t j = 0; j < wa.controlPoints.size(); ++j) {
      EXPECT_EQ(wa.controlPoints[j].position, wb.controlPoints[j].position) << "point " << j;
      EXPECT_EQ(wa.controlPoints[j].closeness, wb.controlPoints[j].closeness) << "point " << j;
      EXPECT_EQ(wa.controlPoints[j].fuzziness, wb.controlPoints[j].fuzziness) << "point " << j;
    }
  }

  expectSamePhysics(a.physics, b.physics);
  ASSERT_EQ(a.forceStrokes.size(), b.forceStrokes.size());
  for (std::size_t i = 0; i < a.forceStrokes.size(); ++i) {
    SCOPED_TRACE("force stroke " + std::to_string(i));
    expectSameStroke(a.forceStrokes[i].stroke, b.forceStrokes[i].stroke);
    EXPECT_EQ(a.forceStrokes[i].strength, b.forceStrokes[i].strength);
    EXPECT_EQ(a.forceStrokes[i].startTime, b.forceStrokes[i].startTime);
    EXPECT_EQ(a.forceStrokes[i].duration, b.forceStrokes[i].duration);
    EXPECT_EQ(a.forceStrokes[i].depth, b.forceStrokes[i].depth);
  }
}

// Every field away from its default, values that are not short decimals (1/3, 0.1f) included.
inline Scene sampleScene() {
  Scene s;
  s.head.kind = HeadDesc::Kind::Obj;
  s.head.path = "heads/bust.obj";
  s.head.scale = 0.01f;
  s.head.scalp = {190.0f, 200.5f, 12.0f, 0.003f};
  s.style.pressureToCloseness = {0.1f, 0.9f, 0.0003f, 0.002f, 1.5f};
  s.style.tiltToFuzziness = {10.0f, 50.0f, 0.0f, 0.8f, 0.7f};
  s.capture.pointSpacingPixels = 9.5f;
  s.capture.surfaceMargin = 0.005f;
  s.capture.maxControlPoints = 40;
  s.capture.loops.minConvexity = 0.8f;
  s.capture.loops.minPoints = 6;
  s.capture.helixPitchFactor = 0.9f;
  s.fuzzinessRadius = 0.015f;
  s.spiralStepDegrees = 25.0f;
  s.render.camera = orbitCamera({0.0f, 0.05f, 0.0f}, 0.8f, 35.0f, 10.0f, 1280, 720, 30.0f);
  s.render.rootColor = {0.1f, 0.2f, 1.0f / 3.0f};
  s.render.samplesPerSegment = 6;

  WispDesc stroke;
  stroke.strandCount = 150;
  stroke.thicknessRoot = 0.0011f;
  stroke.seed = 77;
  stroke.stroke = Stroke{};
  stroke.stroke->camera = orbitCamera({0.0f, 0.05f, 0.0f}, 0.7f, -60.0f, 20.0f, 1280, 720);
  for (int i = 0; i < 20; ++i) {
    StrokeSample sample;
    sample.screen = {640.0f + 3.1f * float(i), 200.0f + 7.7f * float(i)};
    sample.pressure = 0.3f + 0.031f * float(i);
    sample.tiltX = -12.5f + float(i);
    sample.tiltY = 40.0f / 3.0f;
    sample.time = 0.1 * i;
    stroke.stroke->samples.push_back(sample);
  }
  s.wisps.push_back(stroke);

  WispDesc points;
  points.strandCount = 1;
  points.thicknessTip = 0.0002f;
  points.thicknessJitter = 0.0f;
  points.seed = 4000000000u;
  points.rootUV = glm::vec2{0.25f, 0.1f};
  for (int i = 0; i < 5; ++i)
    points.controlPoints.push_back(
        {{0.01f * float(i), 0.12f - 0.03f * float(i), 0.05f}, 0.001f, 0.1f * float(i)});
  s.wisps.push_back(points);

  s.physics.enabled = true;
  s.physics.gravity = {0.1f, -9.8f, 1.0f / 3.0f};
  s.physics.frameRate = 30.0f;
  s.physics.subSteps = 8;
  s.physics.lengthIterations = 6;
  s.physics.damping = 0.05f;
  s.physics.rootStiffness = 0.7f;
  s.physics.bendStiffness = 0.6f;
  s.physics.shapeStiffness = 0.01f;
  s.physics.collisionMargin = 0.002f;
  s.physics.friction = 0.2f;
  s.physics.fieldResolution = 32;
  s.physics.fieldFalloffCells = 2;
  s.physics.distanceResolution = 96;
  s.physics.fullStrands = true;
  for (int k = 0; k < 2; ++k) {
    ForceStrokeDesc f;
    f.stroke.camera = orbitCamera({0.0f, 0.05f, 0.0f}, 0.7f, 20.0f * float(k), 5.0f, 1280, 720);
    for (int i = 0; i < 4; ++i) {
      StrokeSample sample;
      sample.screen = {300.0f + 101.1f * float(i), 350.0f - 2.5f * float(i * k)};
      sample.time = 0.02 * i;
      f.stroke.samples.push_back(sample);
    }
    f.strength = k == 0 ? 35.5f : -12.0f;
    f.startTime = 0.25f * float(k);
    f.duration = k == 0 ? 1.5f : 0.0f;
    f.depth = k == 0 ? ForceStrokeDesc::Depth::Plane : ForceStrokeDesc::Depth::Through;
    s.forceStrokes.push_back(f);
  }
  return s;
}

inline std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const SceneError& e) {
    return e.what();
  }
  return "(no SceneError thrown)";
}

inline std::string parseError(const std::string& text) {
  return messageOf([&] { parseScene(text, "scene.json"); });
}

// The sample scene as a document, edited by the test, then parsed.
inline std::string parseEdited(const std::function<void(Json&)>& edit) {
  Json j = Json::parse(sceneToJson(sampleScene()));
  edit(j);
  return parseError(j.dump(2));
}

#define EXPECT_CONTAINS(text, part) \
  EXPECT_NE(std::string(text).find(part), std::string::npos) << "message: " << (text)

// A fresh folder per test, removed afterwards.
class TempDir {
public:
  TempDir() {
    std::random_device device;
    mPath = fs::temp_directory_path() / ("hs-scene-test-" + std::to_string(device()));
    fs::create_directories(mPath);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(mPath, ec);
  }
  const fs::path& path() const { return mPath; }
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(mPath)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

private:
  fs::path mPath;
};

inline std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

} // namespace hs::compute::scene_test
