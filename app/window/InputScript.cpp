#include "InputScript.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <limits>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "JsonDepth.h"
#include "ParameterRanges.h"

namespace hs::app {

namespace {

using Json = nlohmann::json;

constexpr compute::ParameterRange kPressure = compute::parameterRange("wisps[].stroke.samples[].pressure");
constexpr compute::ParameterRange kTiltX = compute::parameterRange("wisps[].stroke.samples[].tiltX");
constexpr compute::ParameterRange kTiltY = compute::parameterRange("wisps[].stroke.samples[].tiltY");

// A value as a message shows it: its JSON, cut short.
std::string shown(const Json& v) {
  std::string text = v.dump();
  if (text.size() > 40) text = text.substr(0, 40) + "...";
  return text;
}

[[noreturn]] void refuse(const std::string& where, const char* key, const std::string& expected, const std::string& got) {
  throw std::runtime_error(where + "." + key + ": expected " + expected + ", got " + got);
}

// Field `key` of event `e` as a float, `fallback` when absent; anything but a number in `range`
// (when one is given) is refused, naming the field.
float number(const Json& e, const char* key, float fallback, const std::string& where,
             const compute::ParameterRange* range = nullptr) {
  const auto it = e.find(key);
  if (it == e.end()) return fallback;
  const std::string expected = range ? range->text() : "a number";
  if (!it->is_number()) refuse(where, key, expected, shown(*it));
  const double v = it->get<double>();
  if (range ? !range->contains(v) : !(std::isfinite(v) && std::abs(v) <= double(std::numeric_limits<float>::max())))
    refuse(where, key, expected, shown(*it));
  return static_cast<float>(v);
}

// Field `key` as an integer in [lo, hi], `fallback` when absent.
std::int64_t integer(const Json& e, const char* key, std::int64_t fallback, std::int64_t lo, std::int64_t hi,
                     const std::string& where) {
  const auto it = e.find(key);
  if (it == e.end()) return fallback;
  const std::string expected = "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  if (it->is_number_unsigned()) {
    if (it->get<std::uint64_t>() > static_cast<std::uint64_t>(hi)) refuse(where, key, expected, shown(*it));
    return static_cast<std::int64_t>(it->get<std::uint64_t>());
  }
  if (!it->is_number_integer() || it->get<std::int64_t>() < lo || it->get<std::int64_t>() > hi)
    refuse(where, key, expected, shown(*it));
  return it->get<std::int64_t>();
}

// The first of the string fields `keys` the event has, "" when it has none.
std::string text(const Json& e, std::initializer_list<const char*> keys, const std::string& where) {
  for (const char* key : keys) {
    const auto it = e.find(key);
    if (it == e.end()) continue;
    if (!it->is_string()) refuse(where, key, "a string", shown(*it));
    return it->get<std::string>();
  }
  return {};
}

} // namespace

compute::StrokeSample strokeSample(const InputEvent& e, const input::MousePen& mouse, double time) {
  compute::StrokeSample s;
  s.screen = e.position;
  s.pressure = e.pressure;
  const glm::vec2 tilt = e.tilt.value_or(glm::vec2(mouse.tilt(), 0.0f));
  s.tiltX = std::clamp(tilt.x, static_cast<float>(kTiltX.lo), static_cast<float>(kTiltX.hi));
  s.tiltY = std::clamp(tilt.y, static_cast<float>(kTiltY.lo), static_cast<float>(kTiltY.hi));
  s.time = time;
  return s;
}

RecordedScript loadScript(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot open the input script");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw std::runtime_error(path.string() + ": cannot read the input script");
  return parseScript(bytes, path.string());
}

RecordedScript parseScript(std::string_view bytes, const std::string& source) {
  if (const auto tooDeep = compute::findJsonNestingBeyond(bytes))
    throw std::runtime_error(compute::jsonTooDeepMessage(source, *tooDeep));
  Json j;
  try {
    j = Json::parse(bytes);
  } catch (const Json::exception& e) { // a syntax error, or a number too large for a double
    throw std::runtime_error(source + ": not JSON: " + e.what());
  }
  if (!j.is_object()) throw std::runtime_error(source + ": expected an object {\"events\": [...]}, got " + shown(j));
  const auto eventsIt = j.find("events");
  if (eventsIt == j.end()) throw std::runtime_error(source + ": events: expected an array of events, got nothing");
  const Json& events = *eventsIt;
  if (!events.is_array()) throw std::runtime_error(source + ": events: expected an array of events, got " + shown(events));
  RecordedScript script;
  std::uint64_t lastFrame = 0;
  for (std::size_t i = 0; i < events.size(); ++i) {
    const auto& e = events[i];
    const std::string where = source + ": events[" + std::to_string(i) + "]";
    if (!e.is_object()) throw std::runtime_error(where + ": expected an event object, got " + shown(e));
    InputEvent ev;
    const std::string type = text(e, {"type"}, where);
    const auto frame = static_cast<std::uint64_t>(
        integer(e, "frame", static_cast<std::int64_t>(lastFrame), 0, std::numeric_limits<std::int64_t>::max(), where));
    if (frame < lastFrame) throw std::runtime_error(where + ".frame: frames must not go back");
    lastFrame = frame;
    ev.position = {number(e, "x", 0.0f, where), number(e, "y", 0.0f, where)};
    ev.pressure = number(e, "pressure", 0.5f, where, &kPressure);
    ev.amount = number(e, "amount", 0.0f, where);
    ev.text = text(e, {"key", "path", "name"}, where);
    if (type == "down") ev.kind = InputEvent::Kind::Down;
    else if (type == "move") ev.kind = InputEvent::Kind::Move;
    else if (type == "up") ev.kind = InputEvent::Kind::Up;
    else if (type == "pick") ev.kind = InputEvent::Kind::Pick;
    else if (type == "orbit-down") ev.kind = InputEvent::Kind::OrbitDown;
    else if (type == "orbit-up") ev.kind = InputEvent::Kind::OrbitUp;
    else if (type == "zoom") ev.kind = InputEvent::Kind::Zoom;
    else if (type == "key") ev.kind = InputEvent::Kind::Key;
    else if (type == "resize") ev.kind = InputEvent::Kind::Resize;
    else if (type == "screenshot") ev.kind = InputEvent::Kind::Screenshot;
    else if (type == "save") ev.kind = InputEvent::Kind::Save;
    else if (type == "mark") ev.kind = InputEvent::Kind::Mark;
    else if (type == "mouse-tilt") ev.kind = InputEvent::Kind::MouseTilt;
    else if (type == "quit") ev.kind = InputEvent::Kind::Quit;
    else throw std::runtime_error(where + ".type: expected down, move, up, pick, orbit-down, orbit-up, zoom, "
                                  "key, resize, screenshot, save, mark, mouse-tilt or quit, got \"" + type + "\"");
    if (ev.kind == InputEvent::Kind::Mark && ev.text.empty()) throw std::runtime_error(where + ".name: expected a name");
    if (ev.kind == InputEvent::Kind::Resize) {
      ev.size = {static_cast<int>(integer(e, "width", 0, 16, 8192, where)),
                 static_cast<int>(integer(e, "height", 0, 16, 8192, where))};
      if (ev.size.x < 16 || ev.size.y < 16)
        throw std::runtime_error(where + ": expected width and height from 16 to 8192 pixels");
    }
    if ((ev.kind == InputEvent::Kind::Screenshot || ev.kind == InputEvent::Kind::Save) && ev.text.empty())
      throw std::runtime_error(where + ".path: expected a file path");
    const bool pen = ev.kind == InputEvent::Kind::Down || ev.kind == InputEvent::Kind::Move ||
                     ev.kind == InputEvent::Kind::Up;
    // A pen event with a tilt of its own is a tablet's; without one it is the mouse's.
    if (pen && (e.contains("tiltX") || e.contains("tiltY")))
      ev.tilt = glm::vec2(number(e, "tiltX", 0.0f, where, &kTiltX), number(e, "tiltY", 0.0f, where, &kTiltY));
    if (ev.kind == InputEvent::Kind::MouseTilt) {
      if (!e.contains("degrees")) throw std::runtime_error(where + ".degrees: expected the mouse tilt in degrees");
      const compute::ParameterRange mouseTilt{.field = "degrees", .lo = 0, .hi = input::MousePen::maxTiltDegrees()};
      ev.amount = number(e, "degrees", 0.0f, where, &mouseTilt);
    }
    script.events.push_back({frame, ev});
  }
  return script;
}

} // namespace hs::app
