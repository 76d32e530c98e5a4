// Input for the sketching window as events: from GLFW's callbacks, the tablet, or a replayed script
// (docs/desktop.md, "Input scripts"), all handled the same way by the window.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

namespace hs::app {

// One input event, from GLFW's callbacks or from a script: the window handles both the same way.
struct InputEvent {
  enum class Kind { Down, Move, Up, Pick, OrbitDown, OrbitUp, Zoom, Key, Resize, Screenshot, Save, Mark, Quit };
  Kind kind = Kind::Move;
  glm::vec2 position{0.0f}; // window pixels
  float pressure = 0.5f;
  float amount = 0.0f;      // zoom steps
  std::string text;         // key ("ctrl+z", "1", "k", ...), file path, or a mark's name
  float tiltX = 0.0f;       // degrees (a tablet; the mouse has none)
  float tiltY = 0.0f;
  glm::ivec2 size{0};       // resize: the window's new size, pixels
};

struct RecordedScript {
  std::vector<std::pair<std::uint64_t, InputEvent>> events; // (frame, event), in order
};

// {"events": [{"frame": 3, "type": "down", "x": 640, "y": 200, "pressure": 0.6}, ...]}; types
// down, move, up (the pen), pick (select the wisp at x, y), orbit-down, orbit-up, zoom (amount),
// key (key), resize (width, height), screenshot and save (path), mark (name: the frames after it
// are that phase of a --frame-report), quit. Errors name the file and the event.
RecordedScript loadScript(const std::filesystem::path& path);

} // namespace hs::app
