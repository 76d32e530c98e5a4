// Reading scene files (docs/scene-format.md): JSON to Scene, with validation whose messages name
// the file, the field path and what was expected. Every numeric range is kParameterRanges' entry
// (ParameterRanges.h), the one the physics model checks too, so a scene that loads also plays.
// This file reads the scene and its settings; WispReader.cpp the wisps, JsonFieldReader the
// values. SceneWriter.cpp validates what it writes by reading its own document back through
// readSceneDocument, so there is one set of rules and a scene that saves also loads.

#include "Scene.h"

#include <cerrno>
#include <fstream>
#include <iterator>
#include <limits>
#include <new>
#include <string>
#include <system_error>
#include <vector>

#include "SceneFile.h"
#include "SceneJson.h"
#include "SceneSectionReader.h"
#include "UpAxis.h"
#include "hair_shared.h"

namespace hs::compute {
namespace {

using Json = SceneJson;
namespace fs = std::filesystem;

// The table's integer bounds that are limits elsewhere.
static_assert(parameterRange("wisps[].strands").hi == kMaxStrandsPerWisp);
static_assert(parameterRange("capture.maxControlPoints").hi == gpu::kMaxControlPoints);
static_assert(parameterRange("render.samplesPerSegment").hi == gpu::kMaxSamplesPerSegment);
static_assert(parameterRange("keyFrames.keys[].inbetweens").hi == kMaxInbetweens);
static_assert(parameterRange("wisps[].seed").hi == std::numeric_limits<std::uint32_t>::max());
static_assert(parameterRange("keyFrames.seed").hi == std::numeric_limits<std::uint32_t>::max());

} // namespace

HeadDesc SceneSectionReader::head(const Json& v, const std::string& path) const {
  const JsonFields f = object(v, path, {"kind", "path", "scale", "up", "front", "scalp"});
  HeadDesc h;
  readChoice<HeadDesc::Kind>(
      f, "kind", {{"builtin", HeadDesc::Kind::Builtin}, {"obj", HeadDesc::Kind::Obj}, {"ply", HeadDesc::Kind::Ply}},
      h.kind);
  if (const Json* p = f.find("path")) {
    if (!p->is_string()) fail(f.pathOf("path"), "a file path string", describeJson(*p));
    h.path = fs::path(p->get_ref<const std::string&>());
  }
  if (h.kind != HeadDesc::Kind::Builtin && h.path.empty())
    fail(f.pathOf("path"),
         h.kind == HeadDesc::Kind::Obj ? "a path to an OBJ file (required when kind is \"obj\")"
                                       : "a path to a PLY file (required when kind is \"ply\")",
         f.find("path") ? describeJson(*f.find("path")) : "nothing");
  read(f, parameterRange("head.scale"), h.scale);
  read(f, "up", h.up, anyFinite());
  if (!isAxis(h.up))
    fail(f.pathOf("up"), "an axis: [0,1,0], [0,0,1], [1,0,0] or one of them negated", describeJson(*f.find("up")));
  if (const Json* front = f.find("front")) {
    h.front = vector<3>(*front, f.pathOf("front"), anyFinite());
    if (!isAxis(*h.front) || glm::dot(*h.front, h.up) != 0.0f)
      fail(f.pathOf("front"), "an axis perpendicular to \"up\"", describeJson(*front));
  }
  if (const Json* s = f.find("scalp")) {
    const JsonFields sf = object(*s, f.pathOf("scalp"),
                                 {"lateralDegrees", "sagittalDegrees", "backTiltDegrees", "lift"});
    read(sf, parameterRange("head.scalp.lateralDegrees"), h.scalp.lateralDegrees);
    read(sf, parameterRange("head.scalp.sagittalDegrees"), h.scalp.sagittalDegrees);
    read(sf, parameterRange("head.scalp.backTiltDegrees"), h.scalp.backTiltDegrees);
    read(sf, parameterRange("head.scalp.lift"), h.scalp.lift);
  }
  return h;
}

CaptureOptions SceneSectionReader::capture(const Json& v, const std::string& path) const {
  const JsonFields f =
      object(v, path, {"pointSpacingPixels", "surfaceMargin", "maxControlPoints", "loops",
                       "helixPitchFactor"});
  CaptureOptions c;
  read(f, parameterRange("capture.pointSpacingPixels"), c.pointSpacingPixels);
  read(f, parameterRange("capture.surfaceMargin"), c.surfaceMargin);
  read(f, parameterRange("capture.maxControlPoints"), c.maxControlPoints);
  if (const Json* l = f.find("loops")) {
    const JsonFields lf = object(*l, f.pathOf("loops"), {"minConvexity", "minPoints"});
    read(lf, parameterRange("capture.loops.minConvexity"), c.loops.minConvexity);
    read(lf, parameterRange("capture.loops.minPoints"), c.loops.minPoints);
  }
  read(f, parameterRange("capture.helixPitchFactor"), c.helixPitchFactor);
  return c;
}

RenderDesc SceneSectionReader::render(const Json& v, const std::string& path) const {
  const JsonFields f = object(v, path, {"camera", "rootColor", "tipColor", "skinColor", "background",
                                        "samplesPerSegment"});
  RenderDesc r;
  if (const Json* c = f.find("camera")) r.camera = camera(*c, f.pathOf("camera"));
  read(f, parameterRange("render.rootColor"), r.rootColor);
  read(f, parameterRange("render.tipColor"), r.tipColor);
  read(f, parameterRange("render.skinColor"), r.skinColor);
  read(f, parameterRange("render.background"), r.background);
  read(f, parameterRange("render.samplesPerSegment"), r.samplesPerSegment);
  return r;
}

PhysicsDesc SceneSectionReader::physics(const Json& v, const std::string& path) const {
  const JsonFields f = object(v, path,
                              {"enabled", "gravity", "frameRate", "subSteps", "lengthIterations", "damping",
                               "rootStiffness", "bendStiffness", "shapeStiffness", "collisionMargin",
                               "friction", "fieldResolution", "fieldFalloffCells", "distanceResolution",
                               "fullStrands"});
  PhysicsDesc p;
  read(f, "enabled", p.enabled);
  read(f, parameterRange("physics.gravity"), p.gravity);
  read(f, parameterRange("physics.frameRate"), p.frameRate);
  read(f, parameterRange("physics.subSteps"), p.subSteps);
  read(f, parameterRange("physics.lengthIterations"), p.lengthIterations);
  read(f, parameterRange("physics.damping"), p.damping);
  read(f, parameterRange("physics.rootStiffness"), p.rootStiffness);
  read(f, parameterRange("physics.bendStiffness"), p.bendStiffness);
  read(f, parameterRange("physics.shapeStiffness"), p.shapeStiffness);
  read(f, parameterRange("physics.collisionMargin"), p.collisionMargin);
  read(f, parameterRange("physics.friction"), p.friction);
  read(f, parameterRange("physics.fieldResolution"), p.fieldResolution);
  read(f, parameterRange("physics.fieldFalloffCells"), p.fieldFalloffCells);
  read(f, parameterRange("physics.distanceResolution"), p.distanceResolution);
  read(f, "fullStrands", p.fullStrands);
  return p;
}

ForceStrokeDesc SceneSectionReader::forceStroke(const Json& v, const std::string& path) const {
  const JsonFields f = object(v, path, {"stroke", "strength", "startTime", "duration", "depth"});
  ForceStrokeDesc d;
  d.stroke = stroke(required(f, "stroke", "a stroke (an object with camera and samples)"), f.pathOf("stroke"));
  read(f, "strength", d.strength, anyFinite());
  read(f, parameterRange("forceStrokes[].startTime"), d.startTime);
  read(f, "duration", d.duration, anyFinite());
  readChoice<ForceStrokeDesc::Depth>(
      f, "depth", {{"plane", ForceStrokeDesc::Depth::Plane}, {"through", ForceStrokeDesc::Depth::Through}}, d.depth);
  return d;
}

KeyFrameDesc SceneSectionReader::keyFrame(const Json& v, const std::string& path) const {
  const JsonFields f = object(v, path, {"inbetweens", "wisps", "replace", "remove", "add"});
  KeyFrameDesc k;
  read(f, parameterRange("keyFrames.keys[].inbetweens"), k.inbetweens);
  if (const Json* w = f.find("wisps")) {
    if (f.find("replace") || f.find("remove") || f.find("add"))
      fail(path, "either \"wisps\" (a whole hairstyle) or edits (\"replace\", \"remove\", \"add\")",
           "both");
    k.wisps = wispList(*w, f.pathOf("wisps"));
  }
  if (const Json* r = f.find("replace")) {
    const std::string rp = f.pathOf("replace");
    if (!r->is_array()) fail(rp, "an array of {\"wisp\": index, \"with\": wisp}", describeJson(*r));
    for (std::size_t i = 0; i < r->size(); ++i) {
      const JsonFields ef = object((*r)[i], jsonIndexPath(rp, i), {"wisp", "with"});
      WispEdit edit;
      edit.wisp = static_cast<std::uint32_t>(
          integer(required(ef, "wisp", "the index of a wisp of the previous key"), ef.pathOf("wisp"), 0,
                  std::numeric_limits<std::uint32_t>::max()));
      edit.with = wisp(required(ef, "with", "a wisp"), ef.pathOf("with"));
      k.replace.push_back(std::move(edit));
    }
  }
  if (const Json* r = f.find("remove")) {
    const std::string rp = f.pathOf("remove");
    if (!r->is_array()) fail(rp, "an array of wisp indices of the previous key", describeJson(*r));
    for (std::size_t i = 0; i < r->size(); ++i)
      k.remove.push_back(static_cast<std::uint32_t>(
          integer((*r)[i], jsonIndexPath(rp, i), 0, std::numeric_limits<std::uint32_t>::max())));
  }
  if (const Json* a = f.find("add")) k.add = wispList(*a, f.pathOf("add"));
  return k;
}

KeyFrameTimelineDesc SceneSectionReader::keyFrames(const Json& v, const std::string& path) const {
  const JsonFields f = object(v, path, {"keys", "dragNoise", "seed", "matchDistance", "physicsWeight"});
  KeyFrameTimelineDesc t;
  read(f, parameterRange("keyFrames.dragNoise"), t.dragNoise);
  read(f, parameterRange("keyFrames.seed"), t.seed);
  read(f, parameterRange("keyFrames.matchDistance"), t.matchDistance);
  read(f, parameterRange("keyFrames.physicsWeight"), t.physicsWeight);
  const std::string kp = f.pathOf("keys");
  const Json& keys = required(f, "keys", "an array of key frames");
  if (!keys.is_array()) fail(kp, "an array of key frames", describeJson(keys));
  for (std::size_t i = 0; i < keys.size(); ++i) t.keys.push_back(keyFrame(keys[i], jsonIndexPath(kp, i)));
  return t;
}

Scene SceneSectionReader::scene(const Json& root) const {
  if (!root.is_object()) fail("", "an object", describeJson(root));
  // Format and version first: a newer file's new keys should be reported as a version problem.
  const auto top = [&](const char* key) {
    const auto it = root.find(key);
    return it == root.end() ? nullptr : &*it;
  };
  const std::string formatText = std::string("\"") + kSceneFormatName + "\"";
  const Json* format = top("format");
  if (!format) fail("format", formatText, "nothing");
  if (!format->is_string() || format->get_ref<const std::string&>() != kSceneFormatName)
    fail("format", formatText, describeJson(*format));
  const Json* version = top("version");
  if (!version) fail("version", "an integer format version", "nothing");
  if (!version->is_number_integer() || version->get<std::int64_t>() < 1)
    fail("version", "an integer format version >= 1", describeJson(*version));
  if (version->get<std::int64_t>() > kSceneVersion)
    fail("version",
         "a format version this build reads (up to " + std::to_string(kSceneVersion) + ")",
         describeJson(*version) + ", from a newer hairsketch");
  const JsonFields f = object(root, "", {"format", "version", "head", "style", "capture",
                                         "fuzzinessRadius", "spiralStepDegrees", "render", "wisps",
                                         "physics", "forceStrokes", "keyFrames"});

  Scene s;
  s.version = static_cast<int>(version->get<std::int64_t>());
  if (const Json* h = f.find("head")) s.head = head(*h, "head");
  if (const Json* st = f.find("style")) s.style = style(*st, "style", s.style);
  mSceneStyle = s.style;
  if (const Json* c = f.find("capture")) s.capture = capture(*c, "capture");
  read(f, parameterRange("fuzzinessRadius"), s.fuzzinessRadius);
  read(f, parameterRange("spiralStepDegrees"), s.spiralStepDegrees);
  if (const Json* r = f.find("render")) s.render = render(*r, "render");

  const Json& wisps = required(f, "wisps", "an array of wisps");
  if (!wisps.is_array()) fail("wisps", "an array of wisps", describeJson(wisps));
  std::uint64_t totalStrands = 0;
  s.wisps.reserve(wisps.size());
  for (std::size_t i = 0; i < wisps.size(); ++i) {
    s.wisps.push_back(wisp(wisps[i], jsonIndexPath("wisps", i)));
    totalStrands += s.wisps.back().strandCount;
  }
  if (totalStrands > kMaxSceneStrands)
    fail("wisps", "at most " + std::to_string(kMaxSceneStrands) + " strands in total",
         std::to_string(totalStrands) + " strands in total");

  if (const Json* p = f.find("physics")) s.physics = physics(*p, "physics");
  if (const Json* strokes = f.find("forceStrokes")) {
    if (!strokes->is_array()) fail("forceStrokes", "an array of force strokes", describeJson(*strokes));
    s.forceStrokes.reserve(strokes->size());
    for (std::size_t i = 0; i < strokes->size(); ++i)
      s.forceStrokes.push_back(forceStroke((*strokes)[i], jsonIndexPath("forceStrokes", i)));
  }
  if (const Json* k = f.find("keyFrames")) {
    s.keyFrames = keyFrames(*k, "keyFrames");
    resolveKeyFrames(s, source()); // a key with no wisps or an edit of a missing wisp, by name
  }
  return s;
}

Scene readSceneDocument(const SceneJson& document, const std::string& source) { return SceneSectionReader(source).scene(document); }

Scene parseScene(const std::string& jsonText, const std::string& sourceName) {
  try {
    return SceneSectionReader(sourceName).scene(parseJsonText(jsonText, sourceName));
  } catch (const std::bad_alloc&) {
    throw SceneError(sourceName + ": out of memory reading the scene (" + std::to_string(jsonText.size()) + " bytes)");
  }
}

Scene loadScene(const fs::path& path) {
  const std::string source = path.string();
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw SceneError(source + ": cannot open: it is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int error = errno;
    throw SceneError(source + ": cannot open: " +
                     (error ? std::generic_category().message(error) : "unknown error"));
  }
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw SceneError(source + ": cannot open: read failed");
  Scene scene = parseScene(text, source);
  if (!scene.head.path.empty() && scene.head.path.is_relative())
    scene.head.path = path.parent_path() / scene.head.path;
  return scene;
}

} // namespace hs::compute
