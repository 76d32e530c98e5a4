// Reading scene files (docs/scene-format.md): JSON to Scene, with validation whose messages name
// the file, the field path and what was expected. SceneWriter.cpp validates what it writes by
// reading its own document back through readSceneDocument, so there is one set of rules and a
// scene that saves also loads.

#include "Scene.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <span>
#include <string>
#include <system_error>
#include <vector>

#include <nlohmann/json.hpp>

#include "SceneFile.h"
#include "SceneJson.h"
#include "UpAxis.h"
#include "hair_shared.h"

namespace hs::compute {
namespace {

using Json = SceneJson;
namespace fs = std::filesystem;

// ------------------------------------------------------------------------------------------------
// Describing values in messages

std::string formatNumber(double v) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "Infinity" : "-Infinity";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string describe(const Json& v) {
  switch (v.type()) {
  case Json::value_t::null: return "null";
  case Json::value_t::boolean: return v.get<bool>() ? "true" : "false";
  case Json::value_t::number_integer: return std::to_string(v.get<std::int64_t>());
  case Json::value_t::number_unsigned: return std::to_string(v.get<std::uint64_t>());
  case Json::value_t::number_float: return formatNumber(v.get<double>());
  case Json::value_t::string: {
    const auto& s = v.get_ref<const std::string&>();
    if (s.empty()) return "an empty string";
    return "a string (\"" + (s.size() > 40 ? s.substr(0, 40) + "..." : s) + "\")";
  }
  case Json::value_t::array: {
    const bool smallNumbers = v.size() <= 4 && std::all_of(v.begin(), v.end(), [](const Json& e) {
                                return e.is_number();
                              });
    if (smallNumbers && !v.empty()) {
      std::string out = "[";
      for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + describe(v[i]);
      return out + "]";
    }
    if (v.empty()) return "an empty array";
    return "an array of " + std::to_string(v.size()) + (v.size() == 1 ? " element" : " elements");
  }
  case Json::value_t::object: return "an object";
  default: return "nothing";
  }
}

std::string childPath(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

std::string indexPath(const std::string& parent, std::size_t i) {
  return parent + "[" + std::to_string(i) + "]";
}

// An accepted interval of numbers, with the words the messages use for it.
struct Range {
  double lo = -std::numeric_limits<double>::max();
  double hi = std::numeric_limits<double>::max();
  bool loOpen = false;
  bool hiOpen = false;
  std::string text = "a finite number";

  bool contains(double d) const {
    return std::isfinite(d) && (loOpen ? d > lo : d >= lo) && (hiOpen ? d < hi : d <= hi);
  }
};

Range anyFinite() { return {}; }
Range closed(double lo, double hi) {
  return {lo, hi, false, false, "a number in [" + formatNumber(lo) + "," + formatNumber(hi) + "]"};
}
Range openRange(double lo, double hi) {
  return {lo, hi, true, true, "a number in (" + formatNumber(lo) + "," + formatNumber(hi) + ")"};
}
Range openClosed(double lo, double hi) {
  return {lo, hi, true, false, "a number in (" + formatNumber(lo) + "," + formatNumber(hi) + "]"};
}
Range closedOpen(double lo, double hi) {
  return {lo, hi, false, true, "a number in [" + formatNumber(lo) + "," + formatNumber(hi) + ")"};
}
Range atLeast(double lo) {
  return {lo, std::numeric_limits<double>::max(), false, false,
          "a finite number >= " + formatNumber(lo)};
}
Range greaterThan(double lo, const std::string& what = {}) {
  return {lo, std::numeric_limits<double>::max(), true, false,
          "a finite number > " + (what.empty() ? formatNumber(lo) : what)};
}

// ------------------------------------------------------------------------------------------------
// Parsing text. nlohmann refuses a number that overflows a double (1e999) as a parse error; such a
// number is a value problem, not a syntax problem, so it is reported at its field like a NaN would
// be. The SAX wrapper tracks where in the document the parser is, so the overflowing token can be
// blanked out (same length, so byte offsets stay right) and put back as an infinity afterwards.

class TrackingSax {
public:
  explicit TrackingSax(Json& root) : mDom(root, true) {}

  bool null() { return beginValue() && mDom.null(); }
  bool boolean(bool v) { return beginValue() && mDom.boolean(v); }
  bool number_integer(Json::number_integer_t v) { return beginValue() && mDom.number_integer(v); }
  bool number_unsigned(Json::number_unsigned_t v) {
    return beginValue() && mDom.number_unsigned(v);
  }
  bool number_float(Json::number_float_t v, const Json::string_t& s) {
    return beginValue() && mDom.number_float(v, s);
  }
  bool string(Json::string_t& v) { return beginValue() && mDom.string(v); }
  bool binary(Json::binary_t& v) { return beginValue() && mDom.binary(v); }
  bool start_object(std::size_t n) {
    beginValue();
    mFrames.push_back({false, 0, {}});
    return mDom.start_object(n);
  }
  bool key(Json::string_t& k) {
    mFrames.back().key = k;
    return mDom.key(k);
  }
  bool end_object() {
    mFrames.pop_back();
    return mDom.end_object();
  }
  bool start_array(std::size_t n) {
    beginValue();
    mFrames.push_back({true, 0, {}});
    return mDom.start_array(n);
  }
  bool end_array() {
    mFrames.pop_back();
    return mDom.end_array();
  }
  bool parse_error(std::size_t position, const std::string& token,
                   const nlohmann::detail::exception& ex) {
    mErrorPosition = position;
    mErrorToken = token;
    mErrorId = ex.id;
    mErrorMessage = ex.what();
    if (ex.id == 406) mOverflowPointer = currentPointer();
    return false;
  }

  std::size_t errorPosition() const { return mErrorPosition; }
  const std::string& errorToken() const { return mErrorToken; }
  int errorId() const { return mErrorId; }
  const std::string& errorMessage() const { return mErrorMessage; }
  const Json::json_pointer& overflowPointer() const { return mOverflowPointer; }

private:
  struct Frame {
    bool isArray;
    std::size_t count; // values started so far in an array
    std::string key;   // current key in an object
  };

  bool beginValue() {
    if (!mFrames.empty() && mFrames.back().isArray) ++mFrames.back().count;
    return true;
  }

  // The value being parsed when the error came: its enclosing arrays have counted it already,
  // except the innermost one when the failing value is a scalar directly inside it.
  Json::json_pointer currentPointer() const {
    Json::json_pointer p;
    for (std::size_t i = 0; i < mFrames.size(); ++i) {
      const Frame& f = mFrames[i];
      if (!f.isArray) {
        p /= f.key;
      } else {
        const bool innermost = i + 1 == mFrames.size();
        p /= innermost ? f.count : f.count - 1;
      }
    }
    return p;
  }

  nlohmann::detail::json_sax_dom_parser<Json> mDom;
  std::vector<Frame> mFrames;
  std::size_t mErrorPosition = 0;
  std::string mErrorToken;
  int mErrorId = 0;
  std::string mErrorMessage;
  Json::json_pointer mOverflowPointer;
};

Json parseText(std::string text, const std::string& source) {
  std::vector<std::pair<Json::json_pointer, double>> overflows;
  for (;;) {
    Json root;
    TrackingSax sax(root);
    if (Json::sax_parse(text, &sax)) {
      for (const auto& [pointer, value] : overflows) root[pointer] = value;
      return root;
    }
    const std::string& token = sax.errorToken();
    const std::size_t start =
        token.empty() ? std::string::npos : text.rfind(token, sax.errorPosition());
    if (sax.errorId() == 406 && start != std::string::npos) {
      const double inf = std::numeric_limits<double>::infinity();
      overflows.emplace_back(sax.overflowPointer(), token[0] == '-' ? -inf : inf);
      std::string blank(token.size(), ' ');
      blank[0] = '0';
      text.replace(start, token.size(), blank);
      continue;
    }
    // "[json.exception.parse_error.101] parse error at line 1, column 5: syntax error ..."
    std::string detail = sax.errorMessage();
    const std::string marker = "parse error at ";
    if (const auto at = detail.find(marker); at != std::string::npos)
      detail = detail.substr(at + marker.size());
    throw SceneError(source + ": invalid JSON at byte " + std::to_string(sax.errorPosition()) +
                     ": " + detail);
  }
}

// ------------------------------------------------------------------------------------------------
// Reading a document into a Scene

// An object whose keys were checked against the ones its reader knows.
struct Fields {
  const Json& object;
  std::string path;

  const Json* find(const std::string& key) const {
    const auto it = object.find(key);
    return it == object.end() ? nullptr : &*it;
  }
  std::string pathOf(const std::string& key) const { return childPath(path, key); }
};

class Reader {
public:
  explicit Reader(std::string source) : mSource(std::move(source)) {}

  [[noreturn]] void fail(const std::string& path, const std::string& expected,
                         const std::string& got) const {
    throw SceneError(mSource + ": " + (path.empty() ? "(top level)" : path) + ": expected " +
                     expected + ", got " + got);
  }

  Fields object(const Json& v, const std::string& path,
                std::initializer_list<const char*> keys) const {
    if (!v.is_object()) fail(path, "an object", describe(v));
    for (auto it = v.begin(); it != v.end(); ++it) {
      if (std::none_of(keys.begin(), keys.end(), [&](const char* k) { return it.key() == k; })) {
        std::string known;
        for (const char* k : keys) known += (known.empty() ? "" : ", ") + std::string(k);
        fail(path, "only the keys {" + known + "}", "unknown key \"" + it.key() + "\"");
      }
    }
    return {v, path};
  }

  // One of a few names (`"builtin"`, `"obj"` or `"ply"`) into `out`, when the key is there.
  template <typename T>
  void readChoice(const Fields& f, const char* key, std::initializer_list<std::pair<const char*, T>> choices,
                  T& out) const {
    const Json* v = f.find(key);
    if (!v) return;
    std::string expected;
    std::size_t i = 0;
    for (const auto& c : choices) {
      if (i > 0) expected.append(i + 1 == choices.size() ? " or " : ", ");
      expected.append("\"").append(c.first).append("\"");
      ++i;
    }
    if (!v->is_string()) fail(f.pathOf(key), expected, describe(*v));
    for (const auto& c : choices)
      if (v->get_ref<const std::string&>() == c.first) {
        out = c.second;
        return;
      }
    fail(f.pathOf(key), expected, describe(*v));
  }

  double number(const Json& v, const std::string& path, const Range& range) const {
    if (!v.is_number()) fail(path, range.text, describe(v));
    const double d = v.get<double>();
    if (!range.contains(d)) fail(path, range.text, describe(v));
    return d;
  }

  float floatNumber(const Json& v, const std::string& path, const Range& range) const {
    const double d = number(v, path, range);
    if (std::abs(d) > double(std::numeric_limits<float>::max()))
      fail(path, range.text + " within 32-bit float range", describe(v));
    return static_cast<float>(d);
  }

  std::uint64_t integer(const Json& v, const std::string& path, std::uint64_t lo,
                        std::uint64_t hi) const {
    const std::string text = "an integer in [" + std::to_string(lo) + "," + std::to_string(hi) + "]";
    std::uint64_t u = 0;
    if (v.is_number_unsigned()) {
      u = v.get<std::uint64_t>();
    } else if (v.is_number_integer()) {
      const std::int64_t i = v.get<std::int64_t>();
      if (i < 0) fail(path, text, describe(v));
      u = static_cast<std::uint64_t>(i);
    } else if (v.is_number_float()) {
      const double d = v.get<double>();
      if (!(d >= 0.0 && d < 18446744073709551616.0 && d == std::floor(d)))
        fail(path, text, describe(v));
      u = static_cast<std::uint64_t>(d);
    } else {
      fail(path, text, describe(v));
    }
    if (u < lo || u > hi) fail(path, text, describe(v));
    return u;
  }

  template <int N>
  glm::vec<N, float> vector(const Json& v, const std::string& path, const Range& element) const {
    const std::string text = "an array of " + std::to_string(N) + " numbers";
    if (!v.is_array() || v.size() != std::size_t(N)) fail(path, text, describe(v));
    glm::vec<N, float> out;
    for (int i = 0; i < N; ++i)
      out[i] = floatNumber(v[std::size_t(i)], indexPath(path, std::size_t(i)), element);
    return out;
  }

  // Optional fields: the default stays when the key is absent.
  void read(const Fields& f, const char* key, float& out, const Range& range) const {
    if (const Json* v = f.find(key)) out = floatNumber(*v, f.pathOf(key), range);
  }
  void read(const Fields& f, const char* key, double& out, const Range& range) const {
    if (const Json* v = f.find(key)) out = number(*v, f.pathOf(key), range);
  }
  template <class Int>
  void read(const Fields& f, const char* key, Int& out, std::uint64_t lo, std::uint64_t hi) const {
    if (const Json* v = f.find(key)) out = static_cast<Int>(integer(*v, f.pathOf(key), lo, hi));
  }
  template <int N>
  void read(const Fields& f, const char* key, glm::vec<N, float>& out, const Range& element) const {
    if (const Json* v = f.find(key)) out = vector<N>(*v, f.pathOf(key), element);
  }

  void read(const Fields& f, const char* key, bool& out) const {
    if (const Json* v = f.find(key)) {
      if (!v->is_boolean()) fail(f.pathOf(key), "true or false", describe(*v));
      out = v->get<bool>();
    }
  }

  const Json& required(const Fields& f, const char* key, const std::string& expected) const {
    const Json* v = f.find(key);
    if (!v) fail(f.pathOf(key), expected, "nothing");
    return *v;
  }

  Camera camera(const Json& v, const std::string& path) const {
    const Fields f =
        object(v, path, {"eye", "target", "up", "fovYDegrees", "width", "height", "near", "far"});
    Camera c;
    read(f, "eye", c.eye, anyFinite());
    read(f, "target", c.target, anyFinite());
    read(f, "up", c.up, anyFinite());
    read(f, "fovYDegrees", c.fovYDegrees, openRange(1, 179));
    read(f, "width", c.width, 16, 16384);
    read(f, "height", c.height, 16, 16384);
    read(f, "near", c.nearPlane, greaterThan(0));
    read(f, "far", c.farPlane, greaterThan(c.nearPlane, "near (" + formatNumber(c.nearPlane) + ")"));
    const glm::vec3 forward = c.target - c.eye;
    if (glm::length(forward) < 1e-6f)
      fail(f.pathOf("target"), "a point away from eye",
           describe(Json::array({c.target.x, c.target.y, c.target.z})));
    if (glm::length(glm::cross(glm::normalize(forward), c.up)) < 1e-6f * glm::length(c.up) ||
        glm::length(c.up) < 1e-12f)
      fail(f.pathOf("up"), "a vector not parallel to target - eye",
           describe(Json::array({c.up.x, c.up.y, c.up.z})));
    return c;
  }

  StyleCurve curve(const Json& v, const std::string& path, const Range& output,
                   StyleCurve c) const {
    const Fields f = object(v, path, {"inputMin", "inputMax", "outputMin", "outputMax", "gamma"});
    read(f, "inputMin", c.inputMin, anyFinite());
    read(f, "inputMax", c.inputMax, anyFinite());
    read(f, "outputMin", c.outputMin, output);
    read(f, "outputMax", c.outputMax, output);
    read(f, "gamma", c.gamma, greaterThan(0));
    if (!(c.inputMax > c.inputMin))
      fail(f.pathOf("inputMax"), "a number > inputMin (" + formatNumber(c.inputMin) + ")",
           formatNumber(c.inputMax));
    return c;
  }

  Stroke stroke(const Json& v, const std::string& path) const {
    const Fields f = object(v, path, {"camera", "samples"});
    Stroke s;
    if (const Json* c = f.find("camera")) s.camera = camera(*c, f.pathOf("camera"));
    const std::string samplesPath = f.pathOf("samples");
    const Json& samples = required(f, "samples", "an array of at least 2 samples");
    if (!samples.is_array() || samples.size() < 2)
      fail(samplesPath, "an array of at least 2 samples", describe(samples));
    s.samples.reserve(samples.size());
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const Fields sf =
          object(samples[i], indexPath(samplesPath, i),
                 {"x", "y", "pressure", "tiltX", "tiltY", "t"});
      StrokeSample sample;
      const Range position = anyFinite();
      sample.screen.x = floatNumber(required(sf, "x", position.text), sf.pathOf("x"), position);
      sample.screen.y = floatNumber(required(sf, "y", position.text), sf.pathOf("y"), position);
      read(sf, "pressure", sample.pressure, closed(0, 1));
      read(sf, "tiltX", sample.tiltX, closed(-90, 90));
      read(sf, "tiltY", sample.tiltY, closed(-90, 90));
      read(sf, "t", sample.time, atLeast(0));
      s.samples.push_back(sample);
    }
    return s;
  }

  std::vector<CapturedPoint> controlPoints(const Json& v, const std::string& path) const {
    const std::string text =
        "an array of 2 to " + std::to_string(gpu::kMaxControlPoints) + " control points";
    if (!v.is_array() || v.size() < 2 || v.size() > gpu::kMaxControlPoints)
      fail(path, text, describe(v));
    std::vector<CapturedPoint> points;
    points.reserve(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) {
      const Fields f = object(v[i], indexPath(path, i), {"position", "closeness", "fuzziness"});
      CapturedPoint p;
      p.position =
          vector<3>(required(f, "position", "an array of 3 numbers"), f.pathOf("position"),
                    anyFinite());
      read(f, "closeness", p.closeness, atLeast(0));
      read(f, "fuzziness", p.fuzziness, closed(0, 1));
      points.push_back(p);
    }
    return points;
  }

  std::vector<std::vector<glm::vec3>> imitators(const Json& v, const std::string& path) const {
    const std::string text = "an array of at most " + std::to_string(kMaxStrandsPerWisp - 1) + " strands";
    if (!v.is_array() || v.size() > kMaxStrandsPerWisp - 1) fail(path, text, describe(v));
    std::vector<std::vector<glm::vec3>> strands(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) {
      const std::string strandPath = indexPath(path, i);
      const Json& s = v[i];
      if (!s.is_array() || s.size() < 2 || s.size() > gpu::kMaxControlPoints)
        fail(strandPath, "an array of 2 to " + std::to_string(gpu::kMaxControlPoints) + " points [x,y,z]", describe(s));
      strands[i].reserve(s.size());
      for (std::size_t j = 0; j < s.size(); ++j) strands[i].push_back(vector<3>(s[j], indexPath(strandPath, j), anyFinite()));
    }
    return strands;
  }

  // Curves not given keep those of `base`.
  StyleMapping style(const Json& v, const std::string& path, StyleMapping base) const {
    const Fields sf = object(v, path, {"pressureToCloseness", "tiltToFuzziness"});
    if (const Json* c = sf.find("pressureToCloseness"))
      base.pressureToCloseness = curve(*c, sf.pathOf("pressureToCloseness"), atLeast(0), base.pressureToCloseness);
    if (const Json* c = sf.find("tiltToFuzziness"))
      base.tiltToFuzziness = curve(*c, sf.pathOf("tiltToFuzziness"), closed(0, 1), base.tiltToFuzziness);
    return base;
  }

  WispDesc wisp(const Json& v, const std::string& path) const {
    const Fields f = object(v, path, {"strands", "thicknessRoot", "thicknessTip", "thicknessJitter",
                                      "seed", "rootUV", "stroke", "controlPoints", "imitators", "style"});
    WispDesc w;
    // The wisp's own curves; those it does not give are the scene's.
    if (const Json* st = f.find("style")) w.style = style(*st, f.pathOf("style"), mSceneStyle);
    read(f, "strands", w.strandCount, 1, kMaxStrandsPerWisp);
    read(f, "thicknessRoot", w.thicknessRoot, greaterThan(0));
    read(f, "thicknessTip", w.thicknessTip, greaterThan(0));
    read(f, "thicknessJitter", w.thicknessJitter, closedOpen(0, 1));
    read(f, "seed", w.seed, 0, std::numeric_limits<std::uint32_t>::max());
    if (const Json* uv = f.find("rootUV"))
      w.rootUV = vector<2>(*uv, f.pathOf("rootUV"), closed(0, 1));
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

  HeadDesc head(const Json& v, const std::string& path) const {
    const Fields f = object(v, path, {"kind", "path", "scale", "up", "front", "scalp"});
    HeadDesc h;
    readChoice<HeadDesc::Kind>(
        f, "kind", {{"builtin", HeadDesc::Kind::Builtin}, {"obj", HeadDesc::Kind::Obj}, {"ply", HeadDesc::Kind::Ply}},
        h.kind);
    if (const Json* p = f.find("path")) {
      if (!p->is_string()) fail(f.pathOf("path"), "a file path string", describe(*p));
      h.path = fs::path(p->get_ref<const std::string&>());
    }
    if (h.kind != HeadDesc::Kind::Builtin && h.path.empty())
      fail(f.pathOf("path"),
           h.kind == HeadDesc::Kind::Obj ? "a path to an OBJ file (required when kind is \"obj\")"
                                         : "a path to a PLY file (required when kind is \"ply\")",
           f.find("path") ? describe(*f.find("path")) : "nothing");
    read(f, "scale", h.scale, greaterThan(0));
    read(f, "up", h.up, anyFinite());
    if (!isAxis(h.up))
      fail(f.pathOf("up"), "an axis: [0,1,0], [0,0,1], [1,0,0] or one of them negated", describe(*f.find("up")));
    if (const Json* front = f.find("front")) {
      h.front = vector<3>(*front, f.pathOf("front"), anyFinite());
      if (!isAxis(*h.front) || glm::dot(*h.front, h.up) != 0.0f)
        fail(f.pathOf("front"), "an axis perpendicular to \"up\"", describe(*front));
    }
    if (const Json* s = f.find("scalp")) {
      const Fields sf = object(*s, f.pathOf("scalp"),
                               {"lateralDegrees", "sagittalDegrees", "backTiltDegrees", "lift"});
      read(sf, "lateralDegrees", h.scalp.lateralDegrees, openClosed(0, 360));
      read(sf, "sagittalDegrees", h.scalp.sagittalDegrees, openClosed(0, 360));
      read(sf, "backTiltDegrees", h.scalp.backTiltDegrees, closed(-90, 90));
      read(sf, "lift", h.scalp.lift, closed(0, 1));
    }
    return h;
  }

  CaptureOptions capture(const Json& v, const std::string& path) const {
    const Fields f =
        object(v, path, {"pointSpacingPixels", "surfaceMargin", "maxControlPoints", "loops",
                         "helixPitchFactor"});
    CaptureOptions c;
    read(f, "pointSpacingPixels", c.pointSpacingPixels, closed(0.5, 1000));
    read(f, "surfaceMargin", c.surfaceMargin, closed(0, 1));
    read(f, "maxControlPoints", c.maxControlPoints, 2, gpu::kMaxControlPoints);
    if (const Json* l = f.find("loops")) {
      const Fields lf = object(*l, f.pathOf("loops"), {"minConvexity", "minPoints"});
      read(lf, "minConvexity", c.loops.minConvexity, closed(0, 1));
      read(lf, "minPoints", c.loops.minPoints, 3, 10000);
    }
    read(f, "helixPitchFactor", c.helixPitchFactor, openClosed(0, 10));
    return c;
  }

  RenderDesc render(const Json& v, const std::string& path) const {
    const Fields f = object(v, path, {"camera", "rootColor", "tipColor", "skinColor", "background",
                                      "samplesPerSegment"});
    RenderDesc r;
    if (const Json* c = f.find("camera")) r.camera = camera(*c, f.pathOf("camera"));
    read(f, "rootColor", r.rootColor, closed(0, 1));
    read(f, "tipColor", r.tipColor, closed(0, 1));
    read(f, "skinColor", r.skinColor, closed(0, 1));
    read(f, "background", r.background, closed(0, 1));
    read(f, "samplesPerSegment", r.samplesPerSegment, 1, gpu::kMaxSamplesPerSegment);
    return r;
  }

  PhysicsDesc physics(const Json& v, const std::string& path) const {
    const Fields f = object(v, path,
                            {"enabled", "gravity", "frameRate", "subSteps", "lengthIterations", "damping",
                             "rootStiffness", "bendStiffness", "shapeStiffness", "collisionMargin",
                             "friction", "fieldResolution", "fieldFalloffCells", "distanceResolution",
                             "fullStrands"});
    PhysicsDesc p;
    read(f, "enabled", p.enabled);
    read(f, "gravity", p.gravity, anyFinite());
    read(f, "frameRate", p.frameRate, openClosed(0, 1000));
    read(f, "subSteps", p.subSteps, 1, 64);
    read(f, "lengthIterations", p.lengthIterations, 1, 64);
    read(f, "damping", p.damping, closed(0, 1));
    read(f, "rootStiffness", p.rootStiffness, closed(0, 1));
    read(f, "bendStiffness", p.bendStiffness, closed(0, 1));
    read(f, "shapeStiffness", p.shapeStiffness, closed(0, 1));
    read(f, "collisionMargin", p.collisionMargin, atLeast(0));
    read(f, "friction", p.friction, closed(0, 1));
    read(f, "fieldResolution", p.fieldResolution, 1, 256);
    read(f, "fieldFalloffCells", p.fieldFalloffCells, 0, 8);
    read(f, "distanceResolution", p.distanceResolution, 8, 256);
    read(f, "fullStrands", p.fullStrands);
    return p;
  }

  ForceStrokeDesc forceStroke(const Json& v, const std::string& path) const {
    const Fields f = object(v, path, {"stroke", "strength", "startTime", "duration", "depth"});
    ForceStrokeDesc d;
    d.stroke = stroke(required(f, "stroke", "a stroke (an object with camera and samples)"), f.pathOf("stroke"));
    read(f, "strength", d.strength, anyFinite());
    read(f, "startTime", d.startTime, atLeast(0));
    read(f, "duration", d.duration, anyFinite());
    readChoice<ForceStrokeDesc::Depth>(
        f, "depth", {{"plane", ForceStrokeDesc::Depth::Plane}, {"through", ForceStrokeDesc::Depth::Through}}, d.depth);
    return d;
  }

  std::vector<WispDesc> wispList(const Json& v, const std::string& path) const {
    if (!v.is_array()) fail(path, "an array of wisps", describe(v));
    std::vector<WispDesc> out;
    out.reserve(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) out.push_back(wisp(v[i], indexPath(path, i)));
    return out;
  }

  KeyFrameDesc keyFrame(const Json& v, const std::string& path) const {
    const Fields f = object(v, path, {"inbetweens", "wisps", "replace", "remove", "add"});
    KeyFrameDesc k;
    read(f, "inbetweens", k.inbetweens, 1, kMaxInbetweens);
    if (const Json* w = f.find("wisps")) {
      if (f.find("replace") || f.find("remove") || f.find("add"))
        fail(path, "either \"wisps\" (a whole hairstyle) or edits (\"replace\", \"remove\", \"add\")",
             "both");
      k.wisps = wispList(*w, f.pathOf("wisps"));
    }
    if (const Json* r = f.find("replace")) {
      const std::string rp = f.pathOf("replace");
      if (!r->is_array()) fail(rp, "an array of {\"wisp\": index, \"with\": wisp}", describe(*r));
      for (std::size_t i = 0; i < r->size(); ++i) {
        const Fields ef = object((*r)[i], indexPath(rp, i), {"wisp", "with"});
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
      if (!r->is_array()) fail(rp, "an array of wisp indices of the previous key", describe(*r));
      for (std::size_t i = 0; i < r->size(); ++i)
        k.remove.push_back(static_cast<std::uint32_t>(
            integer((*r)[i], indexPath(rp, i), 0, std::numeric_limits<std::uint32_t>::max())));
    }
    if (const Json* a = f.find("add")) k.add = wispList(*a, f.pathOf("add"));
    return k;
  }

  KeyFrameTimelineDesc keyFrames(const Json& v, const std::string& path) const {
    const Fields f = object(v, path, {"keys", "dragNoise", "seed", "matchDistance", "physicsWeight"});
    KeyFrameTimelineDesc t;
    read(f, "dragNoise", t.dragNoise, atLeast(0));
    read(f, "seed", t.seed, 0, std::numeric_limits<std::uint32_t>::max());
    read(f, "matchDistance", t.matchDistance, openClosed(0, 2));
    read(f, "physicsWeight", t.physicsWeight, closed(0, 1));
    const std::string kp = f.pathOf("keys");
    const Json& keys = required(f, "keys", "an array of key frames");
    if (!keys.is_array()) fail(kp, "an array of key frames", describe(keys));
    for (std::size_t i = 0; i < keys.size(); ++i) t.keys.push_back(keyFrame(keys[i], indexPath(kp, i)));
    return t;
  }

  Scene scene(const Json& root) const {
    if (!root.is_object()) fail("", "an object", describe(root));
    // Format and version first: a newer file's new keys should be reported as a version problem.
    const auto top = [&](const char* key) {
      const auto it = root.find(key);
      return it == root.end() ? nullptr : &*it;
    };
    const std::string formatText = std::string("\"") + kSceneFormatName + "\"";
    const Json* format = top("format");
    if (!format) fail("format", formatText, "nothing");
    if (!format->is_string() || format->get_ref<const std::string&>() != kSceneFormatName)
      fail("format", formatText, describe(*format));
    const Json* version = top("version");
    if (!version) fail("version", "an integer format version", "nothing");
    if (!version->is_number_integer() || version->get<std::int64_t>() < 1)
      fail("version", "an integer format version >= 1", describe(*version));
    if (version->get<std::int64_t>() > kSceneVersion)
      fail("version",
           "a format version this build reads (up to " + std::to_string(kSceneVersion) + ")",
           describe(*version) + ", from a newer hairsketch");
    const Fields f = object(root, "", {"format", "version", "head", "style", "capture",
                                       "fuzzinessRadius", "spiralStepDegrees", "render", "wisps",
                                       "physics", "forceStrokes", "keyFrames"});

    Scene s;
    s.version = static_cast<int>(version->get<std::int64_t>());
    if (const Json* h = f.find("head")) s.head = head(*h, "head");
    if (const Json* st = f.find("style")) s.style = style(*st, "style", s.style);
    mSceneStyle = s.style;
    if (const Json* c = f.find("capture")) s.capture = capture(*c, "capture");
    read(f, "fuzzinessRadius", s.fuzzinessRadius, atLeast(0));
    read(f, "spiralStepDegrees", s.spiralStepDegrees, openRange(0, 360));
    if (const Json* r = f.find("render")) s.render = render(*r, "render");

    const Json& wisps = required(f, "wisps", "an array of wisps");
    if (!wisps.is_array()) fail("wisps", "an array of wisps", describe(wisps));
    std::uint64_t totalStrands = 0;
    s.wisps.reserve(wisps.size());
    for (std::size_t i = 0; i < wisps.size(); ++i) {
      s.wisps.push_back(wisp(wisps[i], indexPath("wisps", i)));
      totalStrands += s.wisps.back().strandCount;
    }
    if (totalStrands > kMaxSceneStrands)
      fail("wisps", "at most " + std::to_string(kMaxSceneStrands) + " strands in total",
           std::to_string(totalStrands) + " strands in total");

    if (const Json* p = f.find("physics")) s.physics = physics(*p, "physics");
    if (const Json* strokes = f.find("forceStrokes")) {
      if (!strokes->is_array()) fail("forceStrokes", "an array of force strokes", describe(*strokes));
      s.forceStrokes.reserve(strokes->size());
      for (std::size_t i = 0; i < strokes->size(); ++i)
        s.forceStrokes.push_back(forceStroke((*strokes)[i], indexPath("forceStrokes", i)));
    }
    if (const Json* k = f.find("keyFrames")) {
      s.keyFrames = keyFrames(*k, "keyFrames");
      resolveKeyFrames(s, mSource); // a key with no wisps or an edit of a missing wisp, by name
    }
    return s;
  }

private:
  std::string mSource;
  mutable StyleMapping mSceneStyle; // read before the wisps, for their own style's defaults
};

} // namespace

Scene readSceneDocument(const SceneJson& document, const std::string& source) { return Reader(source).scene(document); }

Scene parseScene(const std::string& jsonText, const std::string& sourceName) {
  return Reader(sourceName).scene(parseText(jsonText, sourceName));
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
