// The desktop sketching window (docs/desktop.md): a GLFW window with a Vulkan swapchain showing the
// head and the hair drawn straight from the GPU buffers every frame. The mouse (or a replayed input
// script) draws wisps in sketch mode and force strokes in physics mode, orbits and zooms; every
// edit is undoable; the scene is saved atomically and autosaved to a recovery file.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "DeviceChoice.h"
#include "HairRenderer.h"

namespace hs::app {

struct DesktopOptions {
  std::optional<std::filesystem::path> scene;    // none: the built-in demo hairstyle, or empty with `blank`
  bool blank = false;                            // start from a head with no hair
  std::optional<std::filesystem::path> script;   // replay this input script, then quit
  std::optional<std::filesystem::path> recovery; // recovery file (default: defaultRecoveryPath)
  bool recover = false;                          // open the recovery file instead of the scene
  glm::uvec2 size{1280, 720};
  // The pen: "auto" (the first hidraw tablet, else none), "hidraw", "hidraw:/dev/hidrawN", "usb"
  // (libusb, detaching the kernel driver), "replay:FILE.hsrec" (a recorded report stream), "none".
  std::string tablet = "auto";
  std::optional<std::filesystem::path> recordTablet; // write the tablet's raw reports here on exit
  bool vsync = true;
  // Samples per pixel of the picture (1, 2, 4 or 8); 0: 8 on a GPU, 1 on a CPU device (lavapipe),
  // where multisampling triples the cost of drawing the hair.
  std::uint32_t samples = 0;
  std::optional<StrandPrimitive> primitive; // none: defaultStrandPrimitive()
  // The strand level of detail: "auto" (the frame budget holds `fps` while the picture moves and
  // refines to full density once it stops), "full", or a strand count. A replayed script draws at
  // full density unless asked, so that its screenshots come out the same on any machine.
  std::optional<std::string> lod;
  double fps = 30.0;
  // Every frame's time, GPU time and level of detail, by the script's marked phases (FrameReport):
  // printed and written here as JSON when the window closes.
  std::optional<std::filesystem::path> frameReport;
};

// True when a window can be opened: a display is set and GLFW initialises with Vulkan support.
bool displayAvailable();

// Runs the window until it is closed (or the script ends); returns the exit code.
int runDesktop(const DesktopOptions& options, const DeviceOptions& device);

} // namespace hs::app
