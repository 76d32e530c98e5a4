// Reading the sketched hair of a scene file (docs/scene-format.md, "wisps[i]"): wisps, their raw
// strokes or captured control points, imported imitators, the cameras strokes were drawn with and
// the style curves pen input goes through. Ranges are kParameterRanges' entries.

#include "SceneSectionReader.h"

#include <string>
#include <vector>

#include "hair_shared.h"

namespace hs::compute {
namespace {

using Json = SceneJson;

constexpr CurveRanges kClosenessCurve{parameterRange("style.pressureToCloseness.outputMin"),
                                      parameterRange("style.pressureToCloseness.outputMax"),
                                      parameterRange("style.pressureToCloseness.gamma")};
constexpr CurveRanges kFuzzinessCurve{parameterRange("style.tiltToFuzziness.outputMin"),
                                      parameterRange("style.tiltToFuzziness.outputMax"),
                                      parameterRange("style.tiltToFuzziness.gamma")};

} // namespace

Camera SceneSectionReader::camera(const Json& v, const std::string& path) const {
  const JsonFields f =
      object(v, path, {"eye", "target", "up", "fovYDegrees", "width", "height", "near", "far"});
  Camera c;
  read(f, "eye", c.eye, anyFinite());
  read(f, "target", c.target, anyFinite());
  read(f, "up", c.up, anyFinite());
  read(f, parameterRange("render.camera.fovYDegrees"), c.fovYDegrees);
  read(f, parameterRange("render.camera.width"), c.width);
  read(f, parameterRange("render.camera.height"), c.height);
  read(f, parameterRange("render.camera.near"), c.nearPlane);
  read(f, "far", c.farPlane, greaterThan(c.nearPlane, "near (" + formatJsonNumber(c.nearPlane) + ")"));
  const glm::vec3 forward = c.target - c.eye;
  if (glm::length(forward) < 1e-6f)
    fail(f.pathOf("target"), "a point away from eye",
         describeJson(Json::array({c.target.x, c.target.y, c.target.z})));
  if (glm::length(glm::cross(glm::normalize(forward), c.up)) < 1e-6f * glm::length(c.up) ||
      glm::length(c.up) < 1e-12f)
    fail(f.pathOf("up"), "a vector not parallel to target - eye",
         describeJson(Json::array({c.up.x, c.up.y, c.up.z})));
  return c;
}

StyleCurve SceneSectionReader::curve(const Json& v, const std::string& path, const CurveRanges& ranges,
                                     StyleCurve c) const {
  const JsonFields f = object(v, path, {"inputMin", "inputMax", "outputMin", "outputMax", "gamma"});
  read(f, "inputMin", c.inputMin, anyFinite());
  read(f, "inputMax", c.inputMax, anyFinite());
  read(f, ranges.outputMin, c.outputMin);
  read(f, ranges.outputMax, c.outputMax);
  read(f, ranges.gamma, c.gamma);
  if (!(c.inputMax > c.inputMin))
    fail(f.pathOf("inputMax"), "a number > inputMin (" + formatJsonNumber(c.inputMin) + ")",
         formatJsonNumber(c.inputMax));
  return c;
}

Stroke SceneSectionReader::stroke(const Json& v, const std::string& path) const {
  const JsonFields f = object(v, path, {"camera", "samples"});
  Stroke s;
  if (const Json* c = f.find("camera")) s.camera = camera(*c, f.pathOf("camera"));
  const std::string samplesPath = f.pathOf("samples");
  const Json& samples = required(f, "samples", "an array of at least 2 samples");
  if (!samples.is_array() || samples.size() < 2)
    fail(samplesPath, "an array of at least 2 samples", describeJson(samples));
  s.samples.reserve(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const JsonFields sf =
        object(samples[i], jsonIndexPath(samplesPath, i),
               {"x", "y", "pressure", "tiltX", "tiltY", "t"});
    StrokeSample sample;
    const ValueRange position = anyFinite();
    sample.screen.x = floatNumber(required(sf, "x", position.text), sf.pathOf("x"), position);
    sample.screen.y = floatNumber(required(sf, "y", position.text), sf.pathOf("y"), position);
    read(sf, parameterRange("wisps[].stroke.samples[].pressure"), sample.pressure);
    read(sf, parameterRange("wisps[].stroke.samples[].tiltX"), sample.tiltX);
    read(sf, parameterRange("wisps[].stroke.samples[].tiltY"), sample.tiltY);
    read(sf, parameterRange("wisps[].stroke.samples[].t"), sample.time);
    s.samples.push_back(sample);
  }
  return s;
}

std::vector<CapturedPoint> SceneSectionReader::controlPoints(const Json& v, const std::string& path) const {
  const std::string text =
      "an array of 2 to " + std::to_string(gpu::kMaxControlPoints) + " control points";
  if (!v.is_array() || v.size() < 2 || v.size() > gpu::kMaxControlPoints)
    fail(path, text, describeJson(v));
  std::vector<CapturedPoint> points;
  points.reserve(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    const JsonFields f = object(v[i], jsonIndexPath(path, i), {"position", "closeness", "fuzziness"});
    CapturedPoint p;
    p.position =
        vector<3>(required(f, "position", "an array of 3 numbers"), f.pathOf("position"),
                  anyFinite());
    read(f, parameterRange("wisps[].controlPoints[].closeness"), p.closeness);
    read(f, parameterRange("wisps[].controlPoints[].fuzziness"), p.fuzziness);
    points.push_back(p);
  }
  return points;
}

std::vector<std::vector<glm::vec3>> SceneSectionReader::imitators(const Json& v, const std::string& path) const {
  const std::string text = "an array of at most " + std::to_string(kMaxStrandsPerWisp - 1) + " strands";
  if (!v.is_array() || v.size() > kMaxStrandsPerWisp - 1) fail(path, text, describeJson(v));
  std::vector<std::vector<glm::vec3>> strands(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string strandPath = jsonIndexPath(path, i);
    const Json& s = v[i];
    if (!s.is_array() || s.size() < 2 || s.size() > gpu::kMaxControlPoints)
      fail(strandPath, "an array of 2 to " + std::to_string(gpu::kMaxControlPoints) + " points [x,y,z]", describeJson(s));
    strands[i].reserve(s.size());
    for (std::size_t j = 0; j < s.size(); ++j) strands[i].push_back(vector<3>(s[j], jsonIndexPath(strandPath, j), anyFinite()));
  }
  return strands;
}

// Curves not given keep those of `base`.
StyleMapping SceneSectionReader::style(const Json& v, const std::string& path, StyleMapping base) const {
  const JsonFields sf = object(v, path, {"pressureToCloseness", "tiltToFuzziness"});
  if (const Json* c = sf.find("pressureToCloseness"))
    base.pressureToCloseness = curve(*c, sf.pathOf("pressureToCloseness"), kClosenessCurve, base.pressureToCloseness);
  if (const Json* c = sf.find("tiltToFuzziness"))
    base.tiltToFuzziness = curve(*c, sf.pathOf("tiltToFuzziness"), kFuzzinessCurve, base.tiltToFuzziness);
  return base;
}

WispDesc SceneSectionReader::wisp(const Json& v, const std::string& path) const {
  const JsonFields f = object(v, path, {"strands", "thicknessRoot", "thicknessTip", "thicknessJitter",
                                        "seed", "rootUV", "stroke", "controlPoints", "imitators", "style"});
  WispDesc w;
  // The wisp's own curves; those it does not give are the scene's.
  if (const Json* st = f.find("style")) w.style = style(*st, f.pathOf("style"), mSceneStyle);
  read(f, parameterRange("wisps[].strands"), w.strandCount);
  read(f, parameterRange("wisps[].thicknessRoot"), w.thicknessRoot);
  read(f, parameterRange("wisps[].thicknessTip"), w.thicknessTip);
  read(f, parameterRange("wisps[].thicknessJitter"), w.thicknessJitter);
  read(f, parameterRange("wisps[].seed"), w.seed);
  if (const Json* uv = f.find("rootUV"))
    w.rootUV = vector<2>(*uv, f.pathOf("rootUV"), rangeOf(parameterRange("wisps[].rootUV")));
  const Json* stroke = f.find("stroke");
  const Json* points = f.find("controlPoints");
  if (stroke && points)
    fail(path, "exactly one of \"stroke\" and \"controlPoints\"", "both");
  if (!stroke && !points)
    fail(path, "exactly one of \"stroke\" and \"controlPoints\"", "neither");
  if (stroke) w.stroke = this->stroke(*stroke, f.pathOf("stroke"));
  if (points) w.controlPoints = controlPoints(*points, f.pathOf("controlPoints"));
  if (const Json* im = f.find("imitators")) {
    if (!points) fail(f.pathOf("imitators"), "imitators only on a wisp given by \"controlPoints\"", "a stroke");
    w.imitators = imitators(*im, f.pathOf("imitators"));
    const std::uint64_t strands = 1 + w.imitators->size();
    if (f.find("strands") && w.strandCount != strands)
      fail(f.pathOf("strands"), std::to_string(strands) + " (the skeleton and its imitators), or no \"strands\"",
           std::to_string(w.strandCount));
    w.strandCount = static_cast<std::uint32_t>(strands);
  }
  return w;
}

std::vector<WispDesc> SceneSectionReader::wispList(const Json& v, const std::string& path) const {
  if (!v.is_array()) fail(path, "an array of wisps", describeJson(v));
  std::vector<WispDesc> out;
  out.reserve(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out.push_back(wisp(v[i], jsonIndexPath(path, i)));
  return out;
}

} // namespace hs::compute
