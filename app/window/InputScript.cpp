#include "InputScript.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "ParameterRanges.h"

namespace hs::app {

namespace {

constexpr compute::ParameterRange kPressure = compute::parameterRange("wisps[].stroke.samples[].pressure");
constexpr compute::ParameterRange kTiltX = compute::parameterRange("wisps[].stroke.samples[].tiltX");
constexpr compute::ParameterRange kTiltY = compute::parameterRange("wisps[].stroke.samples[].tiltY");

// Field `key` of event `e` as a float, `fallback` when absent; anything but a number in `range`
// (when one is given) is refused, naming the field.
float number(const nlohmann::json& e, const char* key, float fallback, const std::string& where,
             const compute::ParameterRange* range = nullptr) {
  const auto it = e.find(key);
  if (it == e.end()) return fallback;
  const std::string expected = range ? range->text() : "a number";
  if (!it->is_number()) throw std::runtime_error(where + "." + key + ": expected " + expected + ", got " + it->dump());
  const double v = it->get<double>();
  if (range ? !range->contains(v) : !std::isfinite(v))
    throw std::runtime_error(where + "." + key + ": expected " + expected + ", got " + it->dump());
  return static_cast<float>(v);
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
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot open the input script");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const std::exception& e) {
    throw std::runtime_error(path.string() + ": not JSON: " + e.what());
  }
  RecordedScript script;
  const auto& events = j.at("events");
  std::uint64_t lastFrame = 0;
  for (std::size_t i = 0; i < events.size(); ++i) {
    const auto& e = events[i];
    const std::string where = path.string() + ": events[" + std::to_string(i) + "]";
    InputEvent ev;
    const std::string type = e.value("type", "");
    const std::uint64_t frame = e.value("frame", lastFrame);
    if (frame < lastFrame) throw std::runtime_error(where + ".frame: frames must not go back");
    lastFrame = frame;
    ev.position = {number(e, "x", 0.0f, where), number(e, "y", 0.0f, where)};
    ev.pressure = number(e, "pressure", 0.5f, where, &kPressure);
    ev.amount = number(e, "amount", 0.0f, where);
    ev.text = e.value("key", e.value("path", e.value("name", std::string())));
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
      ev.size = {e.value("width", 0), e.value("height", 0)};
      if (ev.size.x < 16 || ev.size.y < 16 || ev.size.x > 8192 || ev.size.y > 8192)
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
