// Input for the sketching window as events: from GLFW's callbacks, the tablet, or a replayed script
// (docs/desktop.md, "Input scripts"), all handled the same way by the window.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "MousePen.h"
#include "Stroke.h"

namespace hs::app {

// One input event, from GLFW's callbacks or from a script: the window handles both the same way.
struct InputEvent {
  enum class Kind {
    Down, Move, Up, Pick, OrbitDown, OrbitUp, Zoom, Key, Resize, Screenshot, Save, Mark, MouseTilt, Quit
  };
  Kind kind = Kind::Move;
  glm::vec2 position{0.0f}; // window pixels
  float pressure = 0.5f;
  float amount = 0.0f;      // zoom steps; mouse tilt: the degrees it is set to
  std::string text;         // key ("ctrl+z", "1", "k", ...), file path, or a mark's name
  // The pen's tilt as a tablet reports it, degrees (tiltX, tiltY). None: the pen is the mouse,
  // whose samples carry the window's mouse tilt (MousePen).
  std::optional<glm::vec2> tilt;
  glm::ivec2 size{0};       // resize: the window's new size, pixels
};

// The stroke sample a pen event (down, move, up) adds at `time`: its position and pressure, and
// its tablet tilt, or when it has none (the mouse) the tilt of `mouse`. Tilts are clamped to the
// scene format's [-90,90] degrees.
compute::StrokeSample strokeSample(const InputEvent& e, const input::MousePen& mouse, double time);

struct RecordedScript {
  std::vector<std::pair<std::uint64_t, InputEvent>> events; // (frame, event), in order
};

// {"events": [{"frame": 3, "type": "down", "x": 640, "y": 200, "pressure": 0.6}, ...]}; types
// down, move, up (the pen: the mouse, or a tablet when tiltX or tiltY is given), pick (select the
// wisp at x, y), orbit-down, orbit-up, zoom (amount), key (key), resize (width, height),
// screenshot and save (path), mark (name: the frames after it are that phase of a
// --frame-report), mouse-tilt (degrees: the mouse tilt from then on, as the panel's slider and
// Ctrl+wheel set it), quit. Errors (std::runtime_error) name the file, the event and the field; a
// script nested deeper than compute::kMaxJsonDepth is refused at the byte that goes too deep.
RecordedScript loadScript(const std::filesystem::path& path);
// As loadScript, from the script's text; `source` starts every message.
RecordedScript parseScript(std::string_view text, const std::string& source);

} // namespace hs::app
