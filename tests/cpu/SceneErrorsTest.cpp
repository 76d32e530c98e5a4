// Scene files: one precise message per kind of bad input, naming the file, the field and what was
// expected.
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
#include "SceneFixtures.h"
#include "SceneFile.h"
#include "hair_shared.h"

namespace hs::compute {
namespace {

using namespace scene_test;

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
  // Above 0 as a double, 0 as the float the scene holds: such a scene could not be saved and loaded.
  EXPECT_EQ(parseEdited([](Json& j) { j["wisps"][0]["thicknessRoot"] = 1e-50; }),
            "scene.json: wisps[0].thicknessRoot: expected a finite number > 0, got 1e-50");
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

TEST(SceneIo, PhysicsRanges) {
  EXPECT_EQ(parseEdited([](Json& j) { j["physics"]["subSteps"] = 0; }),
            "scene.json: physics.subSteps: expected an integer in [1,64], got 0");
  EXPECT_EQ(parseEdited([](Json& j) { j["physics"]["lengthIterations"] = 65; }),
            "scene.json: physics.lengthIterations: expected an integer in [1,64], got 65");
  // The solver's ranges (ParameterRanges.h), narrower than a number in [0,1] where it needs them.
  EXPECT_EQ(parseEdited([](Json& j) { j["physics"]["frameRate"] = 0.5; }),
            "scene.json: physics.frameRate: expected a number in [1,1000], got 0.5");
  EXPECT_CONTAINS(parseEdited([](Json& j) { j["physics"]["frameRate"] = 1001; }),
                  "physics.frameRate: expected a number in [1,1000], got 1001");
  for (const char* key : {"rootStiffness", "shapeStiffness", "friction"}) {
    EXPECT_EQ(parseEdited([&](Json& j) { j["physics"][key] = 1.5; }),
              std::string("scene.json: physics.") + key + ": expected a number in [0,1], got 1.5");
    EXPECT_CONTAINS(parseEdited([&](Json& j) { j["physics"][key] = -0.1; }), "got -0.1");
  }
  EXPECT_EQ(parseEdited([](Json& j) { j["physics"]["damping"] = 1; }),
            "scene.json: physics.damping: expected a number in [0,0.999], got 1");
  EXPECT_EQ(parseEdited([](Json& j) { j["physics"]["bendStiffness"] = 0.3; }),
            "scene.json: physics.bendStiffness: expected a number in [0.5,1], got 0.3");
  EXPECT_EQ(parseEdited([](Json& j) { j["physics"]["gravity"][1] = -100000.5; }),
            "scene.json: physics.gravity[1]: expected a number in [-100000,100000], got -100000.5");
  EXPECT_EQ(parseEdited([](Json& j) { j["physics"]["collisionMargin"] = -0.001; }),
            "scene.json: physics.collisionMargin: expected a number in [0,1], got -0.001");
  EXPECT_CONTAINS(parseEdited([](Json& j) { j["physics"]["collisionMargin"] = 2; }),
                  "physics.collisionMargin: expected a number in [0,1], got 2");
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
            "scene: physics.gravity[1]: expected a number in [-100000,100000], got -Infinity");
  s = sampleScene();
  s.physics.collisionMargin = std::numeric_limits<float>::infinity();
  EXPECT_CONTAINS(messageOf([&] { sceneToJson(s); }), "physics.collisionMargin: expected a number in [0,1]");
  // The solver's bound is a float in memory: 0.999 is stored as 0.99900001f, which saves and loads.
  s = sampleScene();
  s.physics.damping = 0.999f;
  EXPECT_EQ(parseScene(sceneToJson(s), "scene.json").physics.damping, 0.999f);
  s.physics.bendStiffness = 0.49f;
  EXPECT_EQ(messageOf([&] { sceneToJson(s); }),
            "scene: physics.bendStiffness: expected a number in [0.5,1], got 0.49");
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

} // namespace
} // namespace hs::compute
