// Reading JSON for scene files (JsonFieldReader.h): text to a document, and values checked against
// their ranges with messages that name the file, the field path and what was expected.

#include "JsonFieldReader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <vector>

#include "JsonDepth.h"
#include "Scene.h"

namespace hs::compute {
namespace {

using Json = SceneJson;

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

} // namespace

// ------------------------------------------------------------------------------------------------
// Describing values in messages

std::string formatJsonNumber(double v) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "Infinity" : "-Infinity";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string describeJson(const Json& v) {
  switch (v.type()) {
  case Json::value_t::null: return "null";
  case Json::value_t::boolean: return v.get<bool>() ? "true" : "false";
  case Json::value_t::number_integer: return std::to_string(v.get<std::int64_t>());
  case Json::value_t::number_unsigned: return std::to_string(v.get<std::uint64_t>());
  case Json::value_t::number_float: return formatJsonNumber(v.get<double>());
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
      for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + describeJson(v[i]);
      return out + "]";
    }
    if (v.empty()) return "an empty array";
    return "an array of " + std::to_string(v.size()) + (v.size() == 1 ? " element" : " elements");
  }
  case Json::value_t::object: return "an object";
  default: return "nothing";
  }
}

std::string jsonChildPath(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

std::string jsonIndexPath(const std::string& parent, std::size_t i) {
  return parent + "[" + std::to_string(i) + "]";
}

Json parseJsonText(std::string text, const std::string& source) {
  if (const auto tooDeep = findJsonNestingBeyond(text)) throw SceneError(jsonTooDeepMessage(source, *tooDeep));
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
// Ranges

bool ValueRange::contains(double d) const {
  return std::isfinite(d) && (loOpen ? d > lo : d >= lo) && (hiOpen ? d < hi : d <= hi);
}

bool ValueRange::containsFloat(float f) const {
  const float l = static_cast<float>(lo);
  const float h = static_cast<float>(hi);
  return std::isfinite(f) && (loOpen ? f > l : f >= l) && (hiOpen ? f < h : f <= h);
}

ValueRange anyFinite() { return {}; }

ValueRange rangeOf(const ParameterRange& range) {
  return {range.lo, range.hi, range.loOpen, range.hiOpen, range.text()};
}

ValueRange greaterThan(double lo, const std::string& what) {
  return {lo, std::numeric_limits<double>::max(), true, false, "a finite number > " + what};
}

// ------------------------------------------------------------------------------------------------
// Reading fields

const Json* JsonFields::find(const std::string& key) const {
  const auto it = object.find(key);
  return it == object.end() ? nullptr : &*it;
}

void JsonFieldReader::fail(const std::string& path, const std::string& expected, const std::string& got) const {
  throw SceneError(mSource + ": " + (path.empty() ? "(top level)" : path) + ": expected " + expected + ", got " +
                   got);
}

JsonFields JsonFieldReader::object(const Json& v, const std::string& path,
                                   std::initializer_list<const char*> keys) const {
  if (!v.is_object()) fail(path, "an object", describeJson(v));
  for (auto it = v.begin(); it != v.end(); ++it) {
    if (std::none_of(keys.begin(), keys.end(), [&](const char* k) { return it.key() == k; })) {
      std::string known;
      for (const char* k : keys) known += (known.empty() ? "" : ", ") + std::string(k);
      fail(path, "only the keys {" + known + "}", "unknown key \"" + it.key() + "\"");
    }
  }
  return {v, path};
}

double JsonFieldReader::number(const Json& v, const std::string& path, const ValueRange& range) const {
  if (!v.is_number()) fail(path, range.text, describeJson(v));
  const double d = v.get<double>();
  if (!range.contains(d)) fail(path, range.text, describeJson(v));
  return d;
}

float JsonFieldReader::floatNumber(const Json& v, const std::string& path, const ValueRange& range) const {
  const double d = number(v, path, range);
  if (std::abs(d) > double(std::numeric_limits<float>::max()))
    fail(path, range.text + " within 32-bit float range", describeJson(v));
  const float f = static_cast<float>(d);
  if (!range.containsFloat(f)) fail(path, range.text, describeJson(v));
  return f;
}

std::uint64_t JsonFieldReader::integer(const Json& v, const std::string& path, std::uint64_t lo,
                                       std::uint64_t hi) const {
  const std::string text = "an integer in [" + std::to_string(lo) + "," + std::to_string(hi) + "]";
  std::uint64_t u = 0;
  if (v.is_number_unsigned()) {
    u = v.get<std::uint64_t>();
  } else if (v.is_number_integer()) {
    const std::int64_t i = v.get<std::int64_t>();
    if (i < 0) fail(path, text, describeJson(v));
    u = static_cast<std::uint64_t>(i);
  } else if (v.is_number_float()) {
    const double d = v.get<double>();
    if (!(d >= 0.0 && d < 18446744073709551616.0 && d == std::floor(d))) fail(path, text, describeJson(v));
    u = static_cast<std::uint64_t>(d);
  } else {
    fail(path, text, describeJson(v));
  }
  if (u < lo || u > hi) fail(path, text, describeJson(v));
  return u;
}

void JsonFieldReader::read(const JsonFields& f, const char* key, bool& out) const {
  if (const Json* v = f.find(key)) {
    if (!v->is_boolean()) fail(f.pathOf(key), "true or false", describeJson(*v));
    out = v->get<bool>();
  }
}

const Json& JsonFieldReader::required(const JsonFields& f, const char* key, const std::string& expected) const {
  const Json* v = f.find(key);
  if (!v) fail(f.pathOf(key), expected, "nothing");
  return *v;
}

} // namespace hs::compute
