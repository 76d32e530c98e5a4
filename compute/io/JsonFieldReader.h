// The generic half of reading a scene file: text to a document, values described for messages, and
// a reader of objects, numbers, integers and vectors that checks each value against its range and
// fails with "SOURCE: PATH: expected WHAT, got WHAT". Ranges come from kParameterRanges
// (ParameterRanges.h) wherever the field has one there. SceneReader.cpp reads the scene's sections
// with it; nothing here knows what a scene holds.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>

#include <glm/glm.hpp>

#include "ParameterRanges.h"
#include "SceneJson.h"

namespace hs::compute {

// Shortest exact decimal; NaN and infinities by name, as the messages print them.
std::string formatJsonNumber(double v);
// A value as messages show it: "NaN", "a string (\"NaN\")", "[1, 2]", "an array of 7 elements".
std::string describeJson(const SceneJson& v);
std::string jsonChildPath(const std::string& parent, const std::string& key);
std::string jsonIndexPath(const std::string& parent, std::size_t i);

// Throws SceneError "SOURCE: invalid JSON at byte N: line L, column C: ...", or "SOURCE: byte N:
// JSON nested deeper than ..." for a text nested deeper than kMaxJsonDepth (JsonDepth.h), found
// before it is parsed. A number too large for a double (1e999) is not a syntax error: it comes back
// as an infinity, refused at its field.
SceneJson parseJsonText(std::string text, const std::string& source);

// An accepted interval of numbers, with the words the messages use for it.
struct ValueRange {
  double lo = -std::numeric_limits<double>::max();
  double hi = std::numeric_limits<double>::max();
  bool loOpen = false;
  bool hiOpen = false;
  std::string text = "a finite number";

  bool contains(double d) const;
  // The value as stored, against the bounds rounded to float: 1e-50 for a "> 0" field becomes
  // 0.0f, which a scene saved from memory could not load again.
  bool containsFloat(float f) const;
};

ValueRange anyFinite();
ValueRange rangeOf(const ParameterRange& range);
// Above a bound that is another field's value; `what` names it in the message ("near (0.01)").
ValueRange greaterThan(double lo, const std::string& what);

// An object whose keys were checked against the ones its reader knows.
struct JsonFields {
  const SceneJson& object;
  std::string path;

  const SceneJson* find(const std::string& key) const;
  std::string pathOf(const std::string& key) const { return jsonChildPath(path, key); }
};

class JsonFieldReader {
public:
  explicit JsonFieldReader(std::string source) : mSource(std::move(source)) {}

  const std::string& source() const { return mSource; }

  [[noreturn]] void fail(const std::string& path, const std::string& expected, const std::string& got) const;

  JsonFields object(const SceneJson& v, const std::string& path, std::initializer_list<const char*> keys) const;

  // One of a few names (`"builtin"`, `"obj"` or `"ply"`) into `out`, when the key is there.
  template <typename T>
  void readChoice(const JsonFields& f, const char* key, std::initializer_list<std::pair<const char*, T>> choices,
                  T& out) const {
    const SceneJson* v = f.find(key);
    if (!v) return;
    std::string expected;
    std::size_t i = 0;
    for (const auto& c : choices) {
      if (i > 0) expected.append(i + 1 == choices.size() ? " or " : ", ");
      expected.append("\"").append(c.first).append("\"");
      ++i;
    }
    if (!v->is_string()) fail(f.pathOf(key), expected, describeJson(*v));
    for (const auto& c : choices)
      if (v->get_ref<const std::string&>() == c.first) {
        out = c.second;
        return;
      }
    fail(f.pathOf(key), expected, describeJson(*v));
  }

  double number(const SceneJson& v, const std::string& path, const ValueRange& range) const;
  float floatNumber(const SceneJson& v, const std::string& path, const ValueRange& range) const;
  std::uint64_t integer(const SceneJson& v, const std::string& path, std::uint64_t lo, std::uint64_t hi) const;
  std::uint64_t integer(const SceneJson& v, const std::string& path, const ParameterRange& range) const {
    return integer(v, path, static_cast<std::uint64_t>(range.lo), static_cast<std::uint64_t>(range.hi));
  }

  template <int N>
  glm::vec<N, float> vector(const SceneJson& v, const std::string& path, const ValueRange& element) const {
    const std::string text = "an array of " + std::to_string(N) + " numbers";
    if (!v.is_array() || v.size() != std::size_t(N)) fail(path, text, describeJson(v));
    glm::vec<N, float> out;
    for (int i = 0; i < N; ++i)
      out[i] = floatNumber(v[std::size_t(i)], jsonIndexPath(path, std::size_t(i)), element);
    return out;
  }

  // Optional fields: the default stays when the key is absent.
  void read(const JsonFields& f, const char* key, float& out, const ValueRange& range) const {
    if (const SceneJson* v = f.find(key)) out = floatNumber(*v, f.pathOf(key), range);
  }
  template <int N>
  void read(const JsonFields& f, const char* key, glm::vec<N, float>& out, const ValueRange& element) const {
    if (const SceneJson* v = f.find(key)) out = vector<N>(*v, f.pathOf(key), element);
  }
  void read(const JsonFields& f, const char* key, bool& out) const;

  // Optional fields with an entry in kParameterRanges: the entry's key, range and words.
  void read(const JsonFields& f, const ParameterRange& range, float& out) const {
    read(f, std::string(range.key()).c_str(), out, rangeOf(range));
  }
  void read(const JsonFields& f, const ParameterRange& range, double& out) const {
    const std::string key(range.key());
    if (const SceneJson* v = f.find(key)) out = number(*v, f.pathOf(key), rangeOf(range));
  }
  template <class Int>
    requires std::is_integral_v<Int>
  void read(const JsonFields& f, const ParameterRange& range, Int& out) const {
    const std::string key(range.key());
    if (const SceneJson* v = f.find(key)) out = static_cast<Int>(integer(*v, f.pathOf(key), range));
  }
  template <int N>
  void read(const JsonFields& f, const ParameterRange& range, glm::vec<N, float>& out) const {
    read(f, std::string(range.key()).c_str(), out, rangeOf(range));
  }

  const SceneJson& required(const JsonFields& f, const char* key, const std::string& expected) const;

private:
  std::string mSource;
};

} // namespace hs::compute
