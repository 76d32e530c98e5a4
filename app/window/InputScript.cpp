#include "InputScript.h"

#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace hs::app {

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
    ev.position = {e.value("x", 0.0f), e.value("y", 0.0f)};
    ev.pressure = e.value("pressure", 0.5f);
    if (!(ev.pressure >= 0.0f && ev.pressure <= 1.0f))
      throw std::runtime_error(where + ".pressure: expected a number in [0,1]");
    ev.amount = e.value("amount", 0.0f);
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
    else if (type == "quit") ev.kind = InputEvent::Kind::Quit;
    else throw std::runtime_error(where + ".type: expected down, move, up, pick, orbit-down, orbit-up, zoom, "
                                  "key, resize, screenshot, save, mark or quit, got \"" + type + "\"");
    if (ev.kind == InputEvent::Kind::Mark && ev.text.empty()) throw std::runtime_error(where + ".name: expected a name");
    if (ev.kind == InputEvent::Kind::Resize) {
      ev.size = {e.value("width", 0), e.value("height", 0)};
      if (ev.size.x < 16 || ev.size.y < 16 || ev.size.x > 8192 || ev.size.y > 8192)
        throw std::runtime_error(where + ": expected width and height from 16 to 8192 pixels");
    }
    if ((ev.kind == InputEvent::Kind::Screenshot || ev.kind == InputEvent::Kind::Save) && ev.text.empty())
      throw std::runtime_error(where + ".path: expected a file path");
    script.events.push_back({frame, ev});
  }
  return script;
}

} // namespace hs::app
