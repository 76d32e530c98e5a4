// Scene files: exact round trips, one precise message per kind of bad input, and saving that never
// damages the previous file.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>

#include <nlohmann/json.hpp>

#include "Scene.h"
#include "SceneFile.h"
#include "hair_shared.h"

namespace hs::compute {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

// Field by field, exact: the file format promises bit-identical floats.
void expectSameCamera(const Camera& a, const Camera& b, const std::string& where) {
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

void expectSameCurve(const StyleCurve& a, const StyleCurve& b) {
  EXPECT_EQ(a.inputMin, b.inputMin);
  EXPECT_EQ(a.inputMax, b.inputMax);
  EXPECT_EQ(a.outputMin, b.outputMin);
  EXPECT_EQ(a.outputMax, b.outputMax);
  EXPECT_EQ(a.gamma, b.gamma);
}

void expectSameStroke(const Stroke& a, const Stroke& b) {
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

void expectSamePhysics(const PhysicsDesc& a, const PhysicsDesc& b) {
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

void expectSameScene(const Scene& a, const Scene& b) {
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
Scene sampleScene() {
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
  s.physics.bendStiffness = 0.4f;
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

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const SceneError& e) {
    return e.what();
  }
  return "(no SceneError thrown)";
}

std::string parseError(const std::string& text) {
  return messageOf([&] { parseScene(text, "scene.json"); });
}

// The sample scene as a document, edited by the test, then parsed.
std::string parseEdited(const std::function<void(Json&)>& edit) {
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

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(SceneIo, RoundTripIsExact) {
  const Scene original = sampleScene();
  const std::string text = sceneToJson(original);
  const Scene back = parseScene(text, "scene.json");
  expectSameScene(original, back);
  EXPECT_EQ(sceneToJson(back), text);
}

TEST(SceneIo, FloatsAreWrittenShort) {
  const std::string text = sceneToJson(sampleScene());
  EXPECT_CONTAINS(text, "\"thicknessRoot\": 0.0011");
  EXPECT_EQ(text.find("0.0011000000"), std::string::npos);
  EXPECT_CONTAINS(text, "\"format\": \"hairsketch-scene\"");
}

TEST(SceneIo, MinimalSceneTakesDefaults) {
  const Scene s = parseScene(R"({"format": "hairsketch-scene", "version": 1, "wisps": [
      {"controlPoints": [{"position": [0, 0.1, 0]}, {"position": [0, 0, 0.1]}]}]})",
                             "min.json");
  const Scene defaults;
  ASSERT_EQ(s.wisps.size(), 1u);
  EXPECT_EQ(s.head.kind, HeadDesc::Kind::Builtin);
  EXPECT_EQ(s.render.samplesPerSegment, defaults.render.samplesPerSegment);
  EXPECT_EQ(s.style.tiltToFuzziness.inputMax, defaults.style.tiltToFuzziness.inputMax);
  EXPECT_EQ(s.wisps[0].strandCount, WispDesc{}.strandCount);
  EXPECT_FALSE(s.wisps[0].rootUV.has_value());
  EXPECT_EQ(s.wisps[0].controlPoints[1].position, glm::vec3(0.0f, 0.0f, 0.1f));
  expectSamePhysics(s.physics, defaults.physics);
  EXPECT_TRUE(s.forceStrokes.empty());
}

TEST(SceneIo, NanInSavedSceneIsRefusedWithItsPath) {
  Scene s = sampleScene();
  s.wisps[0].stroke->samples[12].pressure = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(messageOf([&] { sceneToJson(s); }),
            "scene: wisps[0].stroke.samples[12].pressure: expected a number in [0,1], got NaN");
  TempDir dir;
  EXPECT_EQ(messageOf([&] { saveScene(s, dir.path() / "out.json"); }),
            (dir.path() / "out.json").string() +
                ": wisps[0].stroke.samples[12].pressure: expected a number in [0,1], got NaN");
  EXPECT_TRUE(dir.entries().empty());
}

TEST(SceneIo, OverflowingNumberIsInfinityAtItsField) {
  Json j = Json::parse(sceneToJson(sampleScene()));
  j["wisps"][0]["stroke"]["samples"][3]["pressure"] = 0.123456;
  j["wisps"][1]["controlPoints"][2]["position"][1] = 0.654321;
  std::string text = j.dump();
  text.replace(text.find("0.123456"), 8, "1e999");
  EXPECT_EQ(parseError(text),
            "scene.json: wisps[0].stroke.samples[3].pressure: expected a number in [0,1], got Infinity");
  text = j.dump();
  text.replace(text.find("0.654321"), 8, "-1e999");
  EXPECT_EQ(parseError(text),
            "scene.json: wisps[1].controlPoints[2].position[1]: expected a finite number, got -Infinity");
}

TEST(SceneIo, NonNumbersSayWhatTheyAre) {
  EXPECT_EQ(parseEdited([](Json& j) { j["wisps"][0]["stroke"]["samples"][0]["pressure"] = "NaN"; }),
            "scene.json: wisps[0].stroke.samples[0].pressure: expected a number in [0,1], got a "
            "string (\"NaN\")");
  EXPECT_CONTAINS(parseEdited([](Json& j) { j["fuzzinessRadius"] = nullptr; }),
                  "fuzzinessRadius: expected a finite number >= 0, got null");
  EXPECT_CONTAINS(parseEdited([](Json& j) { j["render"]["camera"]["eye"] = Json::array({1, 2}); }),
                  "render.camera.eye: expected an array of 3 numbers, got [1, 2]");
}

TEST(SceneIo, SyntaxErrorNamesTheByte) {
  const std::string message = parseError(R"({"format": "hairsketch-scene", "version": 1,, "wisps": []})");
  EXPECT_EQ(message.rfind("scene.json: invalid JSON at byte 45: ", 0), 0u) << message;
  EXPECT_EQ(parseError("").rfind("scene.json: invalid JSON at byte ", 0), 0u);
}

TEST(SceneIo, FormatAndVersionAreChecked) {
  EXPECT_CONTAINS(parseError(R"({"version": 1, "wisps": []})"),
                  "scene.json: format: expected \"hairsketch-scene\", got nothing");
  EXPECT_CONTAINS(parseError(R"({"format": "obj", "version": 1, "wisps": []})"),
                  "format: expected \"hairsketch-scene\", got a string (\"obj\")");
  const std::string newer =
      parseError(R"({"format": "hairsketch-scene", "version": 2, "wisps": [], "newThing": 1})");
  EXPECT_CONTAINS(newer, "scene.json: version: expected a format version this build reads (up to 1)");
  EXPECT_CONTAINS(newer, "got 2, from a newer hairsketch");
  EXPECT_CONTAINS(parseError(R"({"format": "hairsketch-scene", "version": 1})"),
                  "wisps: expected an array of wisps, got nothing");
  EXPECT_CONTAINS(parseError("[]"), "scene.json: (top level): expected an object, got an empty array");
}

TEST(SceneIo, UnknownKeysAreNamed) {
  EXPECT_CONTAINS(parseEdited([](Json& j) { j["wisps"][0]["stroke"]["samples"][4]["pressur"] = 1; }),
                  "wisps[0].stroke.samples[4]: expected only the keys {x, y, pressure, tiltX, "
                  "tiltY, t}, got unknown key \"pressur\"");
  EXPECT_CONTAINS(parseEdited([](Json& j) { j["wisp"] = Json::array(); }),
                  "got unknown key \"wisp\"");
  EXPECT_CONTAINS(parseEdited([](Json& j) { j["render"]["camera"]["fov"] = 30; }),
                  "render.camera: expected only the keys");
}

TEST(SceneIo, StrandCountRange) {
  EXPECT_EQ(parseEdited([](Json& j) { j["wisps"][1]["strands"] = 0; }),
            "scene.json: wisps[1].strands: expected an integer in [1,20000], got 0");
  EXPECT_EQ(parseEdited([](Json& j) { j["wisps"][1]["strands"] = 1000000000; }),
            "scene.json: wisps[1].strands: expected an integer in [1,20000], got 1000000000");
  EXPECT_CONTAINS(parseEdited([](Json& j) { j["wisps"][1]["strands"] = 2.5; }),
                  "wisps[1].strands: expected an integer in [1,20000], got 2.5");
  EXPECT_CONTAINS(parseEdited([](Json& j) { j["wisps"][1]["strands"] = -3; }), "got -3");
}

TEST(SceneIo, TotalStrandsAreCapped) {
  Scene s = sampleScene();
  s.wisps.resize(1);
  s.wisps[0].strandCount = kMaxStrandsPerWisp;
  s.wisps.resize(201, s.wisps[0]);
  EXPECT_EQ(messageOf([&] { sceneToJson(s); }),
            "scene: wisps: expected at most 4000000 strands in total, got 4020000 strands in total");
  s.wisps.resize(200);
  EXPECT_NO_THROW(sceneToJson(s));
}

TEST(SceneIo, WispNeedsExactlyOneShape) {
  EXPECT_EQ(parseEdited([](Json& j) { j["wisps"][1]["stroke"] = j["wisps"][0]["stroke"]; }),
            "scene.json: wisps[1]: expected exactly one of \"stroke\" and \"controlPoints\", got both");
  EXPECT_EQ(parseEdited([](Json& j) { j["wisps"][1].erase("controlPoints"); }),
            "scene.json: wisps[1]: expected exactly one of \"stroke\" and \"controlPoints\", got neither");
  Scene s = sampleScene();
  s.wisps[0].controlPoints = s.wisps[1].controlPoints;
  EXPECT_CONTAINS(messageOf([&] { sceneToJson(s); }), "wisps[0]: expected exactly one");
}

TEST(SceneIo, ShapesNeedTwoPoints) {
  EXPECT_EQ(parseEdited([](Json& j) {
              auto& p = j["wisps"][1]["controlPoints"];
              p.erase(p.begin() + 1, p.end());
            }),
            "scene.json: wisps[1].controlPoints: expected an array of 2 to 64 control points, got "
            "an array of 1 element");
  EXPECT_EQ(parseEdited([](Json& j) {
              auto& p = j["wisps"][0]["stroke"]["samples"];
              p.erase(p.begin() + 1, p.end());
            }),
            "scene.json: wisps[0].stroke.samples: expected an array of at least 2 samples, got an "
            "array of 1 element");
  EXPECT_CONTAINS(parseEdited([](Json& j) { j["wisps"][0]["stroke"].erase("samples"); }),
                  "wisps[0].stroke.samples: expected an array of at least 2 samples, got nothing");
  EXPECT_CONTAINS(
      parseEdited([](Json& j) { j["wisps"][1]["controlPoints"][1].erase("position"); }),
      "wisps[1].controlPoints[1].position: expected an array of 3 numbers, got nothing");
}

TEST(SceneIo, CameraRanges) {
  EXPECT_EQ(parseEdited([](Json& j) { j["render"]["camera"]["width"] = 8; }),
            "scene.json: render.camera.width: expected an integer in [16,16384], got 8");
  EXPECT_CONTAINS(parseEdited([](Json& j) { j["wisps"][0]["stroke"]["camera"]["height"] = 20000; }),
                  "wisps[0].stroke.camera.height: expected an integer in [16,16384], got 20000");
  EXPECT_CONTAINS(parseEdited([](Json& j) { j["render"]["camera"]["fovYDegrees"] = 179; }),
                  "render.camera.fovYDegrees: expected a number in (1,179), got 179");
  EXPECT_CONTAINS(parseEdited([](Json& j) { j["render"]["camera"]["fovYDegrees"] = 1; }),
                  "render.camera.fovYDegrees: expected a number in (1,179), got 1");
  EXPECT_CONTAINS(parseEdited([](Json& j) { j["render"]["camera"]["far"] = 0.001; }),
                  "render.camera.far: expected a finite number > near");
  EXPECT_CONTAINS(parseEdited([](Json& j) {
                    j["render"]["camera"]["up"] = Json::array({0, 0, 0});
                  }),
                  "render.camera.up: expected a vector not parallel to target - eye, got [0, 0, 0]");
}

TEST(SceneIo, ThicknessColoursAndSampling) {
  EXPECT_EQ(parseEdited([](Json& j) { j["wisps"][0]["thicknessRoot"] = 0; }),
            "scene.json: wisps[0].thicknessRoot: expected a finite number > 0, got 0");
  EXPECT_CONTAINS(parseEdited([](Json& j) { j["wisps"][1]["thicknessTip"] = -0.001; }),
                  "wisps[1].thicknessTip: expected a finite number > 0, got -0.001");
  Scene s = sampleScene();
  s.wisps[1].thicknessTip = std::numeric_limits<float>::infinity();
  EXPECT_EQ(messageOf([&] { sceneToJson(s); }),
            "scene: wisps[1].thicknessTip: expected a finite number > 0, got Infinity");
  EXPECT_EQ(parseEdited([](Json& j) { j["render"]["tipColor"][2] = 1.5; }),
            "scene.json: render.tipColor[2]: expected a number in [0,1], got 1.5");
  EXPECT_CONTAINS(parseEdited([](Json& j) { j["render"]["background"][0] = -0.1; }),
                  "render.background[0]: expected a number in [0,1], got -0.1");
  const std::string range = "[1," + std::to_string(gpu::kMaxSamplesPerSegment) + "]";
  EXPECT_EQ(parseEdited([](Json& j) { j["render"]["samplesPerSegment"] = 0; }),
            "scene.json: render.samplesPerSegment: expected an integer in " + range + ", got 0");
  EXPECT_CONTAINS(parseEdited([](Json& j) {
                    j["render"]["samplesPerSegment"] = gpu::kMaxSamplesPerSegment + 1;
                  }),
                  "render.samplesPerSegment: expected an integer in " + range);
}

TEST(SceneIo, HeadIsChecked) {
  EXPECT_CONTAINS(parseEdited([](Json& j) { j["head"].erase("path"); }),
                  "head.path: expected a path to an OBJ file (required when kind is \"obj\"), got "
                  "nothing");
  EXPECT_CONTAINS(parseEdited([](Json& j) { j["head"]["kind"] = "mesh"; }),
                  "head.kind: expected \"builtin\", \"obj\" or \"ply\", got a string (\"mesh\")");
  EXPECT_CONTAINS(parseEdited([](Json& j) { j["head"]["scalp"]["lateralDegrees"] = 0; }),
                  "head.scalp.lateralDegrees: expected a number in (0,360], got 0");
  EXPECT_CONTAINS(parseEdited([](Json& j) { j["style"]["tiltToFuzziness"]["inputMax"] = 0; }),
                  "style.tiltToFuzziness.inputMax: expected a number > inputMin (10), got 0");
}

TEST(SceneIo, PhysicsRoundTripsAndTakesDefaults) {
  const Scene original = sampleScene();
  const Scene back = parseScene(sceneToJson(original), "scene.json");
  expectSamePhysics(original.physics, back.physics);
  ASSERT_EQ(back.forceStrokes.size(), 2u);
  EXPECT_EQ(back.forceStrokes[1].duration, 0.0f);
  EXPECT_EQ(back.forceStrokes[1].stroke.samples[3].screen, original.forceStrokes[1].stroke.samples[3].screen);

  // A partial physics object keeps the struct's defaults for the rest; a bare force stroke too.
  const Scene partial = parseScene(R"({"format": "hairsketch-scene", "version": 1, "wisps": [],
      "physics": {"subSteps": 2, "fullStrands": true},
      "forceStrokes": [{"stroke": {"samples": [{"x": 10, "y": 20}, {"x": 30, "y": 20}]}}]})",
                                   "partial.json");
  PhysicsDesc expected;
  expected.subSteps = 2;
  expected.fullStrands = true;
  expectSamePhysics(partial.physics, expected);
  ASSERT_EQ(partial.forceStrokes.size(), 1u);
  const ForceStrokeDesc defaults;
  EXPECT_EQ(partial.forceStrokes[0].strength, defaults.strength);
  EXPECT_EQ(partial.forceStrokes[0].startTime, defaults.startTime);
  EXPECT_EQ(partial.forceStrokes[0].duration, defaults.duration);
  EXPECT_EQ(partial.forceStrokes[0].depth, ForceStrokeDesc::Depth::Plane);
  expectSameCamera(partial.forceStrokes[0].stroke.camera, Camera{}, "default camera");
  EXPECT_EQ(partial.forceStrokes[0].stroke.samples[1].screen, glm::vec2(30.0f, 20.0f));
}

TEST(SceneIo, PhysicsRanges) {
  EXPECT_EQ(parseEdited([](Json& j) { j["physics"]["subSteps"] = 0; }),
            "scene.json: physics.subSteps: expected an integer in [1,64], got 0");
  EXPECT_EQ(parseEdited([](Json& j) { j["physics"]["lengthIterations"] = 65; }),
            "scene.json: physics.lengthIterations: expected an integer in [1,64], got 65");
  EXPECT_EQ(parseEdited([](Json& j) { j["physics"]["frameRate"] = 0; }),
            "scene.json: physics.frameRate: expected a number in (0,1000], got 0");
  EXPECT_CONTAINS(parseEdited([](Json& j) { j["physics"]["frameRate"] = 1001; }),
                  "physics.frameRate: expected a number in (0,1000], got 1001");
  for (const char* key : {"damping", "rootStiffness", "bendStiffness", "shapeStiffness", "friction"}) {
    EXPECT_EQ(parseEdited([&](Json& j) { j["physics"][key] = 1.5; }),
              std::string("scene.json: physics.") + key + ": expected a number in [0,1], got 1.5");
    EXPECT_CONTAINS(parseEdited([&](Json& j) { j["physics"][key] = -0.1; }), "got -0.1");
  }
  EXPECT_EQ(parseEdited([](Json& j) { j["physics"]["collisionMargin"] = -0.001; }),
            "scene.json: physics.collisionMargin: expected a finite number >= 0, got -0.001");
  EXPECT_EQ(parseEdited([](Json& j) { j["physics"]["fieldResolution"] = 0; }),
            "scene.json: physics.fieldResolution: expected an integer in [1,256], got 0");
  EXPECT_CONTAINS(parseEdited([](Json& j) { j["physics"]["fieldResolution"] = 10000; }),
                  "physics.fieldResolution: expected an integer in [1,256], got 10000");
  EXPECT_EQ(parseEdited([](Json& j) { j["physics"]["fieldFalloffCells"] = 9; }),
            "scene.json: physics.fieldFalloffCells: expected an integer in [0,8], got 9");
  EXPECT_EQ(parseEdited([](Json& j) { j["physics"]["distanceResolution"] = 4; }),
            "scene.json: physics.distanceResolution: expected an integer in [8,256], got 4");
  EXPECT_EQ(parseEdited([](Json& j) { j["physics"]["enabled"] = "yes"; }),
            "scene.json: physics.enabled: expected true or false, got a string (\"yes\")");
  EXPECT_CONTAINS(parseEdited([](Json& j) { j["physics"]["fullStrands"] = 1; }),
                  "physics.fullStrands: expected true or false, got 1");
  EXPECT_CONTAINS(parseEdited([](Json& j) { j["physics"]["gravity"] = Json::array({0, -9.8}); }),
                  "physics.gravity: expected an array of 3 numbers, got [0, -9.8]");
  EXPECT_CONTAINS(parseEdited([](Json& j) { j["physics"]["substeps"] = 2; }),
                  "physics: expected only the keys {enabled, gravity, frameRate, subSteps");
  EXPECT_CONTAINS(parseEdited([](Json& j) { j["physics"] = 3; }), "physics: expected an object, got 3");

  // NaN and infinities in a scene built in C++ are refused by name when saving.
  Scene s = sampleScene();
  s.physics.friction = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(messageOf([&] { sceneToJson(s); }), "scene: physics.friction: expected a number in [0,1], got NaN");
  s = sampleScene();
  s.physics.gravity.y = -std::numeric_limits<float>::infinity();
  EXPECT_EQ(messageOf([&] { sceneToJson(s); }),
            "scene: physics.gravity[1]: expected a finite number, got -Infinity");
  s = sampleScene();
  s.physics.collisionMargin = std::numeric_limits<float>::infinity();
  EXPECT_CONTAINS(messageOf([&] { sceneToJson(s); }), "physics.collisionMargin: expected a finite number >= 0");
  s = sampleScene();
  s.physics.subSteps = 0;
  EXPECT_EQ(messageOf([&] { sceneToJson(s); }), "scene: physics.subSteps: expected an integer in [1,64], got 0");
}

TEST(SceneIo, ForceStrokesAreChecked) {
  EXPECT_EQ(parseEdited([](Json& j) {
              auto& p = j["forceStrokes"][1]["stroke"]["samples"];
              p.erase(p.begin() + 1, p.end());
            }),
            "scene.json: forceStrokes[1].stroke.samples: expected an array of at least 2 samples, got an "
            "array of 1 element");
  EXPECT_EQ(parseEdited([](Json& j) { j["forceStrokes"][0].erase("stroke"); }),
            "scene.json: forceStrokes[0].stroke: expected a stroke (an object with camera and samples), got "
            "nothing");
  EXPECT_EQ(parseEdited([](Json& j) { j["forceStrokes"][0]["startTime"] = -1; }),
            "scene.json: forceStrokes[0].startTime: expected a finite number >= 0, got -1");
  EXPECT_EQ(parseEdited([](Json& j) { j["forceStrokes"][0]["depth"] = "deep"; }),
            "scene.json: forceStrokes[0].depth: expected \"plane\" or \"through\", got a string (\"deep\")");
  EXPECT_CONTAINS(parseEdited([](Json& j) { j["forceStrokes"][0]["stroke"]["samples"][2]["x"] = "left"; }),
                  "forceStrokes[0].stroke.samples[2].x: expected a finite number, got a string (\"left\")");
  EXPECT_CONTAINS(parseEdited([](Json& j) { j["forceStrokes"][1]["stroke"]["camera"]["width"] = 2; }),
                  "forceStrokes[1].stroke.camera.width: expected an integer in [16,16384], got 2");
  EXPECT_CONTAINS(parseEdited([](Json& j) { j["forceStrokes"][1]["gust"] = true; }),
                  "forceStrokes[1]: expected only the keys {stroke, strength, startTime, duration, depth}, got unknown "
                  "key \"gust\"");
  EXPECT_EQ(parseEdited([](Json& j) { j["forceStrokes"] = Json::object(); }),
            "scene.json: forceStrokes: expected an array of force strokes, got an object");

  Scene s = sampleScene();
  s.forceStrokes[1].strength = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(messageOf([&] { sceneToJson(s); }), "scene: forceStrokes[1].strength: expected a finite number, got NaN");
  s = sampleScene();
  s.forceStrokes[0].duration = std::numeric_limits<float>::infinity();
  EXPECT_EQ(messageOf([&] { sceneToJson(s); }),
            "scene: forceStrokes[0].duration: expected a finite number, got Infinity");
  s = sampleScene();
  s.forceStrokes[0].stroke.samples[1].screen.x = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(messageOf([&] { sceneToJson(s); }),
            "scene: forceStrokes[0].stroke.samples[1].x: expected a finite number, got NaN");
}

TEST(SceneIo, MissingFileSaysWhy) {
  TempDir dir;
  const fs::path missing = dir.path() / "nope.json";
  EXPECT_EQ(messageOf([&] { loadScene(missing); }),
            missing.string() + ": cannot open: No such file or directory");
  EXPECT_CONTAINS(messageOf([&] { loadScene(dir.path()); }), ": cannot open: it is a directory");
}

TEST(SceneIo, SaveAndLoadResolveHeadPathAgainstTheFile) {
  TempDir dir;
  Scene s = sampleScene();
  s.head.path = dir.path() / "heads" / "bust.obj"; // absolute: written as is
  saveScene(s, dir.path() / "a.json");
  Scene loaded = loadScene(dir.path() / "a.json");
  expectSameScene(s, loaded);

  // Relative in the file: relative to the file's folder.
  s.head.path = "heads/bust.obj";
  const fs::path sub = dir.path() / "scenes";
  fs::create_directories(sub);
  {
    std::ofstream out(sub / "b.json");
    out << sceneToJson(s);
  }
  loaded = loadScene(sub / "b.json");
  EXPECT_EQ(loaded.head.path, sub / "heads" / "bust.obj");

  // A relative path in memory (to the working directory) is rewritten for the new file's folder.
  const fs::path cwd = fs::current_path();
  fs::current_path(dir.path());
  s.head.path = "heads/bust.obj";
  saveScene(s, "scenes/c.json");
  fs::current_path(cwd);
  const Json written = Json::parse(readFile(sub / "c.json"));
  EXPECT_EQ(written["head"]["path"], "../heads/bust.obj");
  EXPECT_EQ(fs::weakly_canonical(loadScene(sub / "c.json").head.path),
            fs::weakly_canonical(dir.path() / "heads" / "bust.obj"));
}

TEST(SceneIo, FailedSaveLeavesThePreviousFile) {
  TempDir dir;
  const fs::path target = dir.path() / "scene.json";
  saveScene(sampleScene(), target);
  const std::string before = readFile(target);
  ASSERT_FALSE(before.empty());

  Scene bad = sampleScene();
  bad.render.rootColor.g = std::numeric_limits<float>::quiet_NaN();
  EXPECT_CONTAINS(messageOf([&] { saveScene(bad, target); }),
                  "render.rootColor[1]: expected a number in [0,1], got NaN");
  EXPECT_EQ(readFile(target), before);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"scene.json"});

  // The write itself fails: the target is a folder, so the rename cannot replace it.
  const fs::path folder = dir.path() / "folder.json";
  fs::create_directories(folder / "inside");
  EXPECT_CONTAINS(messageOf([&] { saveScene(sampleScene(), folder); }),
                  folder.string() + ": cannot write: ");
  EXPECT_TRUE(fs::is_directory(folder / "inside"));
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"folder.json", "scene.json"}));

  // The folder does not exist: nothing is created anywhere.
  EXPECT_CONTAINS(messageOf([&] { saveScene(sampleScene(), dir.path() / "no" / "x.json"); }),
                  ": cannot write: ");
  EXPECT_EQ(readFile(target), before);
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"folder.json", "scene.json"}));
}

TEST(SceneIo, SaveReplacesAnExistingFile) {
  TempDir dir;
  const fs::path target = dir.path() / "scene.json";
  {
    std::ofstream out(target);
    out << "old";
  }
  Scene s = sampleScene();
  s.head.path = dir.path() / "bust.obj";
  saveScene(s, target);
  EXPECT_EQ(readFile(target), sceneToJson(s));
  expectSameScene(loadScene(target), s);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"scene.json"});
}

} // namespace
} // namespace hs::compute
