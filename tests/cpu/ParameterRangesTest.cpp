// The parameter table (ParameterRanges.h) walked entry by entry: the scene reader accepts a value
// at each closed bound (or just inside an open one) and refuses one just outside, naming the file
// and the entry's field; every physics value that loads also builds a physics model (a scene that
// loads, plays), and the limits the other modules check for themselves are the table's.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "ForceField.h"
#include "HeadDistanceField.h"
#include "ParameterRanges.h"
#include "PhysicsModel.h"
#include "PreparedScene.h"
#include "Scene.h"
#include "SceneFile.h"

namespace hs::compute {
namespace {

using Json = nlohmann::ordered_json;

const ParameterRange& entry(std::string_view field) {
  for (const ParameterRange& r : kParameterRanges)
    if (r.field == field) return r;
  throw std::invalid_argument("no table entry " + std::string(field));
}

// A captured wisp on the built-in head (the CLI's small scene), so the scene also prepares.
Json capturedWisp() {
  return Json::parse(R"({"strands": 8, "rootUV": [0.5, 0.1], "controlPoints": [
      {"position": [0.0, 0.0804, 0.079], "closeness": 0.001},
      {"position": [0.0, 0.086, 0.1], "closeness": 0.001, "fuzziness": 0.1},
      {"position": [0.01, 0.07, 0.115], "closeness": 0.0012, "fuzziness": 0.2}]})");
}

Json strokeWisp() {
  return Json::parse(R"({"strands": 8, "stroke": {"samples": [
      {"x": 640, "y": 200, "pressure": 0.5}, {"x": 650, "y": 260, "pressure": 0.5}]}})");
}

// A scene with every section an entry lives in, so that each field has a place to go.
Json fullScene(bool strokeFirst) {
  Json j = Json::parse(R"({"format": "hairsketch-scene", "version": 1,
      "head": {"kind": "builtin", "scalp": {}},
      "style": {"pressureToCloseness": {}, "tiltToFuzziness": {}},
      "capture": {"loops": {}},
      "render": {"camera": {}},
      "physics": {},
      "forceStrokes": [{"stroke": {"samples": [{"x": 10, "y": 20}, {"x": 30, "y": 20}]}}],
      "keyFrames": {"keys": [{}]}})");
  j["wisps"] = Json::array({strokeFirst ? strokeWisp() : capturedWisp()});
  return j;
}

Json physicsScene() {
  Json j = Json::parse(R"({"format": "hairsketch-scene", "version": 1, "physics": {}})");
  j["wisps"] = Json::array({capturedWisp()});
  return j;
}

// The field's first place: "wisps[].stroke.samples[].pressure" -> "wisps[0].stroke.samples[0].pressure".
std::string firstPlace(const ParameterRange& r) {
  std::string path(r.field);
  for (std::size_t at = path.find("[]"); at != std::string::npos; at = path.find("[]")) path.replace(at, 2, "[0]");
  return path;
}

// Where a message points: the field, or with more than one component the first of them
// ("render.rootColor[0]").
std::string concretePath(const ParameterRange& r) {
  return r.components > 1 ? firstPlace(r) + "[0]" : firstPlace(r);
}

Json::json_pointer pointerOf(const std::string& path) {
  std::string p = "/";
  for (char c : path) {
    if (c == '.' || c == '[') p += '/';
    else if (c != ']') p += c;
  }
  return Json::json_pointer(p);
}

// A value inside the range, for the components the walk does not move.
double insideValue(const ParameterRange& r) {
  if (r.hasLo() && r.hasHi()) return 0.5 * (r.lo + r.hi);
  return r.hasLo() ? r.lo + 1.0 : 0.0;
}

Json valueOf(const ParameterRange& r, double v) {
  if (r.kind == ParameterRange::Kind::Integer) return static_cast<std::int64_t>(v);
  return v;
}

// `scene` with the entry's field at its first place set to `v`.
Json withValue(Json scene, const ParameterRange& r, double v) {
  const std::string path = firstPlace(r);
  if (r.components > 1) {
    Json a = Json::array();
    for (int i = 0; i < r.components; ++i) a.push_back(i == 0 ? valueOf(r, v) : valueOf(r, insideValue(r)));
    scene[pointerOf(path)] = a;
  } else {
    scene[pointerOf(path)] = valueOf(r, v);
  }
  return scene;
}

// The next float past `bound` toward `toward`, as the double the file will hold: the reader
// stores floats, so "just past" a bound is one float step.
double floatStep(double bound, double toward) {
  return static_cast<double>(std::nextafter(static_cast<float>(bound), static_cast<float>(toward)));
}

// Values the reader must accept: each closed bound, or one float step inside an open one.
std::vector<double> acceptedValues(const ParameterRange& r) {
  std::vector<double> values;
  if (r.hasLo()) values.push_back(r.loOpen ? floatStep(r.lo, r.hasHi() ? r.hi : r.lo + 1.0) : r.lo);
  if (r.hasHi()) values.push_back(r.hiOpen ? floatStep(r.hi, r.lo) : r.hi);
  return values;
}

// Values the reader must refuse: an open bound itself, one step past a closed one (an integer
// step for integers).
std::vector<double> refusedValues(const ParameterRange& r) {
  const bool integer = r.kind == ParameterRange::Kind::Integer;
  const double inf = ParameterRange::kUnbounded;
  std::vector<double> values;
  if (r.hasLo()) values.push_back(r.loOpen ? r.lo : integer ? r.lo - 1.0 : floatStep(r.lo, -inf));
  if (r.hasHi()) values.push_back(r.hiOpen ? r.hi : integer ? r.hi + 1.0 : floatStep(r.hi, inf));
  return values;
}

std::string refusal(const Json& scene) {
  try {
    parseScene(scene.dump(), "scene.json");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(ParameterRanges, EveryBoundIsWhereTheReaderPutsIt) {
  for (const ParameterRange& r : kParameterRanges) {
    SCOPED_TRACE(std::string(r.field) + ", " + r.text());
    const Json base = fullScene(r.field.starts_with("wisps[].stroke."));
    ASSERT_NO_THROW(parseScene(base.dump(), "scene.json"));
    EXPECT_FALSE(acceptedValues(r).empty()) << "an entry without a bound has no place in the table";
    for (const double v : acceptedValues(r)) {
      const Json scene = withValue(base, r, v);
      EXPECT_NO_THROW(parseScene(scene.dump(), "scene.json")) << "value " << scene[pointerOf(concretePath(r))];
    }
    const std::string expected = "scene.json: " + concretePath(r) + ": expected " + r.text() + ", got ";
    for (const double v : refusedValues(r)) {
      const Json scene = withValue(base, r, v);
      const std::string message = refusal(scene);
      EXPECT_EQ(message.rfind(expected, 0), 0u) << "value " << scene[pointerOf(concretePath(r))] << ": " << message;
    }
  }
}

TEST(ParameterRanges, NonFiniteValuesAreRefusedByName) {
  for (const ParameterRange& r : kParameterRanges) {
    if (r.kind == ParameterRange::Kind::Integer) continue; // an integer cannot be infinite
    SCOPED_TRACE(std::string(r.field));
    const Json base = fullScene(r.field.starts_with("wisps[].stroke."));
    std::string text = withValue(base, r, 123456.5).dump();
    text.replace(text.find("123456.5"), 8, "-1e999"); // parsed as -infinity at its field
    try {
      parseScene(text, "scene.json");
      ADD_FAILURE() << "accepted -Infinity";
    } catch (const SceneError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("scene.json: " + concretePath(r) + ": expected " + r.text(), 0), 0u)
          << e.what();
    }
  }
}

// The physics model checks the same entries, so no value that loads fails when play starts.
TEST(ParameterRanges, APhysicsSceneThatLoadsBuildsItsModel) {
  const Scene defaults = parseScene(physicsScene().dump(), "scene.json");
  const PreparedScene prepared = prepareScene(defaults, "scene.json");
  ASSERT_TRUE(prepared.distance);
  const float margin = defaults.physics.collisionMargin;
  const auto pushOut = [&](glm::vec3 p) { return prepared.distance->pushOutside(p, margin); };
  int walked = 0;
  for (const ParameterRange& r : kParameterRanges) {
    if (!r.field.starts_with("physics.")) continue;
    for (const double v : acceptedValues(r)) {
      SCOPED_TRACE(std::string(r.field) + " = " + std::to_string(v));
      const Scene scene = parseScene(withValue(physicsScene(), r, v).dump(), "scene.json");
      EXPECT_NO_THROW(buildPhysicsModel(prepared.layout, prepared.wisps, prepared.patch, *prepared.head,
                                        scene.physics, pushOut));
      EXPECT_NO_THROW(dynamicsParams(scene.physics, 1));
      ++walked;
    }
  }
  EXPECT_GE(walked, 2 * 13);
  // The hybrid's weight (buildHybridModel, compute/gpu) is checked with the same entry.
  for (const double v : acceptedValues(entry("keyFrames.physicsWeight"))) {
    const Scene scene =
        parseScene(withValue(fullScene(false), entry("keyFrames.physicsWeight"), v).dump(), "scene.json");
    EXPECT_NO_THROW(checkParameter(entry("keyFrames.physicsWeight"), scene.keyFrames.physicsWeight));
  }
}

TEST(ParameterRanges, TheModelRefusesInTheReadersWords) {
  PhysicsDesc p;
  p.bendStiffness = 0.3f;
  try {
    dynamicsParams(p, 1);
    ADD_FAILURE() << "bendStiffness 0.3 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "physics.bendStiffness: expected a number in [0.5,1], got 0.3");
  }
  p = PhysicsDesc{};
  p.gravity.z = 150000.5f;
  try {
    dynamicsParams(p, 1);
    ADD_FAILURE() << "gravity 150000.5 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "physics.gravity[2]: expected a number in [-100000,100000], got 150000.5");
  }
  p = PhysicsDesc{};
  p.lengthIterations = 65;
  EXPECT_THROW(dynamicsParams(p, 1), std::invalid_argument);
  p = PhysicsDesc{};
  p.damping = 0.999f; // the bound as the float the reader stores
  EXPECT_NO_THROW(dynamicsParams(p, 1));
  EXPECT_THROW(checkParameter(entry("keyFrames.physicsWeight"), 1.5f), std::invalid_argument);
}

// Resolutions are checked again where the grids are built; those limits are the table's.
TEST(ParameterRanges, GridLimitsAreTheTables) {
  const ParameterRange& distance = entry("physics.distanceResolution");
  EXPECT_EQ(distance.lo, HeadDistanceField::kMinResolution);
  EXPECT_EQ(distance.hi, HeadDistanceField::kMaxResolution);
  const ParameterRange& field = entry("physics.fieldResolution");
  EXPECT_EQ(field.lo, kMinForceGridResolution);
  EXPECT_EQ(field.hi, kMaxForceGridResolution);
  EXPECT_EQ(entry("physics.fieldFalloffCells").hi, kMaxForceFalloffCells);
}

TEST(ParameterRanges, EntriesSayWhatTheyAre) {
  EXPECT_EQ(entry("physics.bendStiffness").text(), "a number in [0.5,1]");
  EXPECT_EQ(entry("physics.subSteps").text(), "an integer in [1,64]");
  EXPECT_EQ(entry("wisps[].thicknessRoot").text(), "a finite number > 0");
  EXPECT_EQ(entry("fuzzinessRadius").text(), "a finite number >= 0");
  EXPECT_EQ(entry("spiralStepDegrees").text(), "a number in (0,360)");
  EXPECT_EQ(entry("wisps[].strands").key(), "strands");
  EXPECT_EQ(entry("fuzzinessRadius").key(), "fuzzinessRadius");
  EXPECT_TRUE(entry("physics.damping").containsFloat(0.999f));
  EXPECT_FALSE(entry("physics.damping").contains(0.9990001));
}

} // namespace
} // namespace hs::compute
