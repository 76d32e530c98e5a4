// A wisp's own pressure -> closeness and tilt -> fuzziness curves: read and written with the scene,
// missing curves taken from the scene's, and used when its stroke is captured.
#include <gtest/gtest.h>

#include "DemoScene.h"
#include "PreparedScene.h"
#include "Scene.h"
#include "SceneFile.h"

namespace hs::compute {
namespace {

TEST(WispStyle, OwnCurvesRoundTripAndDefaultToTheScenes) {
  const std::string wisp = R"({"rootUV": [0.5, 0.5], "controlPoints": [{"position": [0, 0.1, 0]}, {"position": [0, 0, 0.05]}])";
  const std::string text = R"({"format": "hairsketch-scene", "version": 1,
    "style": {"tiltToFuzziness": {"inputMin": 0, "inputMax": 45, "outputMin": 0, "outputMax": 0.5, "gamma": 1}},
    "wisps": [)" + wisp + "}, " + wisp + R"(, "style": {"pressureToCloseness": {"inputMin": 0, "inputMax": 1,
      "outputMin": 0.001, "outputMax": 0.004, "gamma": 2}}}]})";
  const Scene scene = parseScene(text, "styles.json");
  ASSERT_FALSE(scene.wisps[0].style);
  ASSERT_TRUE(scene.wisps[1].style);
  EXPECT_FLOAT_EQ(scene.wisps[1].style->pressureToCloseness.outputMax, 0.004f);
  EXPECT_FLOAT_EQ(scene.wisps[1].style->pressureToCloseness.gamma, 2.0f);
  EXPECT_FLOAT_EQ(scene.wisps[1].style->tiltToFuzziness.inputMax, 45.0f); // the scene's curve
  const std::string saved = sceneToJson(scene);
  EXPECT_EQ(sceneToJson(parseScene(saved, "again.json")), saved);
  EXPECT_THROW(parseScene(text.substr(0, text.size() - 3) + R"(, "gamma": -1}}}]})", "bad.json"), SceneError);
}

TEST(WispStyle, CaptureUsesTheWispsOwnCurves) {
  Scene scene = makeDemoScene();
  scene.wisps.resize(1);
  scene.wisps.push_back(scene.wisps[0]);
  StyleMapping wide = scene.style;
  wide.pressureToCloseness.outputMin *= 2.0f;
  wide.pressureToCloseness.outputMax *= 2.0f;
  scene.wisps[1].style = wide;
  const PreparedScene prepared = prepareScene(scene, "styles");
  ASSERT_EQ(prepared.wisps.size(), 2u);
  const auto& plain = prepared.wisps[0].points;
  const auto& own = prepared.wisps[1].points;
  ASSERT_EQ(plain.size(), own.size());
  for (std::size_t j = 0; j < plain.size(); ++j) {
    EXPECT_EQ(own[j].position, plain[j].position); // the same stroke, the same shape
    EXPECT_NEAR(own[j].closeness, 2.0f * plain[j].closeness, 1e-7f);
  }
}

} // namespace
} // namespace hs::compute
