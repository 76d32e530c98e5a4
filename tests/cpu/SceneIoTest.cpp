// Scene files: exact round trips, defaults, and saving that never damages the previous file.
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
