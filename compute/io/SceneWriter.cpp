// Writing scene files (docs/scene-format.md): Scene to JSON with floats printed as the shortest
// decimal that reads back exactly, validated by reading the document back before anything is
// written, and saved atomically so a failed save never damages the previous file.

#include "Scene.h"

#include <charconv>
#include <cmath>
#include <span>
#include <string>
#include <system_error>

#include "AtomicFile.h"
#include "SceneFile.h"
#include "SceneJson.h"
#include "UpAxis.h"

namespace hs::compute {
namespace {

using Json = SceneJson;
namespace fs = std::filesystem;

// ------------------------------------------------------------------------------------------------
// Writing

// The shortest decimal that reads back as the same float, so files say 0.0012 rather than
// 0.0012000000569969416; falls back to the exact double when reading through double would round
// differently.
Json jsonNumber(float f) {
  if (!std::isfinite(f)) return double(f);
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, f);
  double d = 0.0;
  std::from_chars(buf, r.ptr, d);
  return static_cast<float>(d) == f ? d : double(f);
}

template <int N>
Json jsonVector(const glm::vec<N, float>& v) {
  Json a = Json::array();
  for (int i = 0; i < N; ++i) a.push_back(jsonNumber(v[i]));
  return a;
}

Json toJson(const Camera& c) {
  return Json{{"eye", jsonVector(c.eye)},       {"target", jsonVector(c.target)},
              {"up", jsonVector(c.up)},         {"fovYDegrees", jsonNumber(c.fovYDegrees)},
              {"width", c.width},           {"height", c.height},
              {"near", jsonNumber(c.nearPlane)}, {"far", jsonNumber(c.farPlane)}};
}

Json toJson(const StyleCurve& c) {
  return Json{{"inputMin", jsonNumber(c.inputMin)},   {"inputMax", jsonNumber(c.inputMax)},
              {"outputMin", jsonNumber(c.outputMin)}, {"outputMax", jsonNumber(c.outputMax)},
              {"gamma", jsonNumber(c.gamma)}};
}

Json toJson(const Stroke& stroke) {
  Json samples = Json::array();
  for (const StrokeSample& s : stroke.samples)
    samples.push_back(Json{{"x", jsonNumber(s.screen.x)},     {"y", jsonNumber(s.screen.y)},
                           {"pressure", jsonNumber(s.pressure)}, {"tiltX", jsonNumber(s.tiltX)},
                           {"tiltY", jsonNumber(s.tiltY)},    {"t", s.time}});
  return Json{{"camera", toJson(stroke.camera)}, {"samples", std::move(samples)}};
}

Json toJson(const PhysicsDesc& p) {
  return Json{{"enabled", p.enabled},
              {"gravity", jsonVector(p.gravity)},
              {"frameRate", jsonNumber(p.frameRate)},
              {"subSteps", p.subSteps},
              {"lengthIterations", p.lengthIterations},
              {"damping", jsonNumber(p.damping)},
              {"rootStiffness", jsonNumber(p.rootStiffness)},
              {"bendStiffness", jsonNumber(p.bendStiffness)},
              {"shapeStiffness", jsonNumber(p.shapeStiffness)},
              {"collisionMargin", jsonNumber(p.collisionMargin)},
              {"friction", jsonNumber(p.friction)},
              {"fieldResolution", p.fieldResolution},
              {"fieldFalloffCells", p.fieldFalloffCells},
              {"distanceResolution", p.distanceResolution},
              {"fullStrands", p.fullStrands}};
}

Json toJson(const ForceStrokeDesc& f) {
  return Json{{"stroke", toJson(f.stroke)},
              {"strength", jsonNumber(f.strength)},
              {"startTime", jsonNumber(f.startTime)},
              {"duration", jsonNumber(f.duration)},
              {"depth", f.depth == ForceStrokeDesc::Depth::Through ? "through" : "plane"}};
}

Json toJson(const WispDesc& w) {
  Json j{{"strands", w.strandCount},
         {"thicknessRoot", jsonNumber(w.thicknessRoot)},
         {"thicknessTip", jsonNumber(w.thicknessTip)},
         {"thicknessJitter", jsonNumber(w.thicknessJitter)},
         {"seed", w.seed}};
  if (w.rootUV) j["rootUV"] = jsonVector(*w.rootUV);
  if (w.style)
    j["style"] = Json{{"pressureToCloseness", toJson(w.style->pressureToCloseness)},
                      {"tiltToFuzziness", toJson(w.style->tiltToFuzziness)}};
  if (w.stroke) j["stroke"] = toJson(*w.stroke);
  // Written when present even alongside a stroke, so validation can refuse the pair by name.
  if (!w.controlPoints.empty()) {
    Json points = Json::array();
    for (const CapturedPoint& p : w.controlPoints)
      points.push_back(Json{{"position", jsonVector(p.position)},
                            {"closeness", jsonNumber(p.closeness)},
                            {"fuzziness", jsonNumber(p.fuzziness)}});
    j["controlPoints"] = std::move(points);
  }
  if (w.imitators) {
    Json strands = Json::array();
    for (const std::vector<glm::vec3>& strand : *w.imitators) {
      Json points = Json::array();
      for (const glm::vec3& p : strand) points.push_back(jsonVector(p));
      strands.push_back(std::move(points));
    }
    j["imitators"] = std::move(strands);
  }
  return j;
}

Json toJson(const KeyFrameTimelineDesc& t) {
  Json keys = Json::array();
  for (const KeyFrameDesc& k : t.keys) {
    Json key{{"inbetweens", k.inbetweens}};
    if (k.wisps) {
      Json wisps = Json::array();
      for (const WispDesc& w : *k.wisps) wisps.push_back(toJson(w));
      key["wisps"] = std::move(wisps);
    }
    // Edits are written when present even alongside "wisps", so validation refuses the pair by name.
    if (!k.replace.empty()) {
      Json replace = Json::array();
      for (const WispEdit& e : k.replace) replace.push_back(Json{{"wisp", e.wisp}, {"with", toJson(e.with)}});
      key["replace"] = std::move(replace);
    }
    if (!k.remove.empty()) key["remove"] = k.remove;
    if (!k.add.empty()) {
      Json add = Json::array();
      for (const WispDesc& w : k.add) add.push_back(toJson(w));
      key["add"] = std::move(add);
    }
    keys.push_back(std::move(key));
  }
  return Json{{"dragNoise", jsonNumber(t.dragNoise)},
              {"seed", t.seed},
              {"matchDistance", jsonNumber(t.matchDistance)},
              {"physicsWeight", jsonNumber(t.physicsWeight)},
              {"keys", std::move(keys)}};
}

Json toJson(const Scene& s, const fs::path& headPath) {
  const ScalpFitOptions& scalp = s.head.scalp;
  Json head{{"kind", s.head.kind == HeadDesc::Kind::Obj   ? "obj"
                    : s.head.kind == HeadDesc::Kind::Ply ? "ply"
                                                         : "builtin"}};
  if (!headPath.empty()) head["path"] = headPath.generic_string();
  head["scale"] = jsonNumber(s.head.scale);
  head["up"] = jsonVector(s.head.up);
  head["front"] = jsonVector(s.head.front ? *s.head.front : defaultFront(s.head.up));
  head["scalp"] = Json{{"lateralDegrees", jsonNumber(scalp.lateralDegrees)},
                       {"sagittalDegrees", jsonNumber(scalp.sagittalDegrees)},
                       {"backTiltDegrees", jsonNumber(scalp.backTiltDegrees)},
                       {"lift", jsonNumber(scalp.lift)}};

  Json wisps = Json::array();
  for (const WispDesc& w : s.wisps) wisps.push_back(toJson(w));
  Json forceStrokes = Json::array();
  for (const ForceStrokeDesc& f : s.forceStrokes) forceStrokes.push_back(toJson(f));

  const RenderDesc& r = s.render;
  Json document{
      {"format", kSceneFormatName},
      {"version", s.version},
      {"head", std::move(head)},
      {"style",
       Json{{"pressureToCloseness", toJson(s.style.pressureToCloseness)},
            {"tiltToFuzziness", toJson(s.style.tiltToFuzziness)}}},
      {"capture",
       Json{{"pointSpacingPixels", jsonNumber(s.capture.pointSpacingPixels)},
            {"surfaceMargin", jsonNumber(s.capture.surfaceMargin)},
            {"maxControlPoints", s.capture.maxControlPoints},
            {"loops", Json{{"minConvexity", jsonNumber(s.capture.loops.minConvexity)},
                           {"minPoints", s.capture.loops.minPoints}}},
            {"helixPitchFactor", jsonNumber(s.capture.helixPitchFactor)}}},
      {"fuzzinessRadius", jsonNumber(s.fuzzinessRadius)},
      {"spiralStepDegrees", jsonNumber(s.spiralStepDegrees)},
      {"render",
       Json{{"camera", toJson(r.camera)},
            {"rootColor", jsonVector(r.rootColor)},
            {"tipColor", jsonVector(r.tipColor)},
            {"skinColor", jsonVector(r.skinColor)},
            {"background", jsonVector(r.background)},
            {"samplesPerSegment", r.samplesPerSegment}}},
      {"wisps", std::move(wisps)},
      {"physics", toJson(s.physics)},
      {"forceStrokes", std::move(forceStrokes)}};
  if (s.keyFrames.enabled()) document["keyFrames"] = toJson(s.keyFrames);
  return document;
}

// Containers go on one line when they fit in kLineWidth columns (a stroke sample, a vector, a
// style curve), otherwise one element per line: thousands of samples stay readable and diffable.
constexpr std::size_t kLineWidth = 100;

// Appends v on one line; gives up (returns false) as soon as the line would pass `limit`, so
// trying the whole document first costs no more than a line.
bool printInline(const Json& v, std::string& out, std::size_t limit) {
  if (v.is_object()) {
    out += '{';
    bool first = true;
    for (auto it = v.begin(); it != v.end(); ++it) {
      out += first ? "" : ", ";
      out += Json(it.key()).dump() + ": ";
      if (out.size() > limit || !printInline(it.value(), out, limit)) return false;
      first = false;
    }
    out += '}';
  } else if (v.is_array()) {
    out += '[';
    for (std::size_t i = 0; i < v.size(); ++i) {
      out += i ? ", " : "";
      if (!printInline(v[i], out, limit)) return false;
    }
    out += ']';
  } else {
    out += v.dump();
  }
  return out.size() <= limit;
}

void print(const Json& v, std::size_t indent, std::size_t column, std::string& out) {
  std::string line;
  const std::size_t limit = column < kLineWidth ? kLineWidth - column : 0;
  if (!v.is_structured() || v.empty() || printInline(v, line, limit)) {
    if (!v.is_structured() || v.empty()) {
      line.clear();
      printInline(v, line, std::numeric_limits<std::size_t>::max());
    }
    out += line;
    return;
  }
  const std::string pad(indent + 2, ' ');
  out += v.is_object() ? "{\n" : "[\n";
  std::size_t i = 0;
  for (auto it = v.begin(); it != v.end(); ++it, ++i) {
    out += pad;
    std::size_t childColumn = pad.size();
    if (v.is_object()) {
      const std::string key = Json(it.key()).dump() + ": ";
      out += key;
      childColumn += key.size();
    }
    print(it.value(), indent + 2, childColumn, out);
    out += i + 1 < v.size() ? ",\n" : "\n";
  }
  out += std::string(indent, ' ') + (v.is_object() ? "}" : "]");
}

std::string validatedText(const Json& document, const std::string& source) {
  readSceneDocument(document, source);
  std::string out;
  try {
    print(document, 0, 0, out);
  } catch (const nlohmann::json::exception& e) {
    // dump() refuses strings that are not UTF-8; only head.path can hold one.
    throw SceneError(source + ": head.path: expected UTF-8 text, got bytes that are not (" +
                     std::string(e.what()) + ")");
  }
  return out + "\n";
}

// A relative path in memory is relative to the working directory; in a file, to the file's folder.
fs::path headPathForFile(const fs::path& headPath, const fs::path& sceneFile) {
  if (headPath.empty() || headPath.is_absolute()) return headPath;
  std::error_code ec;
  const fs::path head = fs::absolute(headPath, ec).lexically_normal();
  if (ec) return headPath;
  const fs::path folder = fs::absolute(sceneFile, ec).parent_path().lexically_normal();
  if (ec) return headPath;
  const fs::path relative = head.lexically_relative(folder);
  return relative.empty() ? headPath : relative;
}

} // namespace

std::string sceneToJson(const Scene& scene) {
  return validatedText(toJson(scene, scene.head.path), "scene");
}

void saveScene(const Scene& scene, const fs::path& path) {
  const std::string source = path.string();
  const std::string text =
      validatedText(toJson(scene, headPathForFile(scene.head.path, path)), source);

  try {
    writeFileAtomically(path, std::as_bytes(std::span(text.data(), text.size())));
  } catch (const FileWriteError& e) {
    throw SceneError(e.what()); // already "PATH: cannot write: REASON"
  }
}

} // namespace hs::compute
