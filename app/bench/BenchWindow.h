// The window rows of `hairsketch bench` (docs/performance.md, "Window frames"): scripted sessions
// replayed through the real sketching window (runDesktop) on the demo hairstyle at 1280x720 with
// the frame budget on (--lod auto, --fps 30, no vsync), each phase of a session a row: an idle
// frame, a stroke drawn across the hairstyle, orbiting, the picture settling after the orbit,
// physics mode, and key-frame playback of the demo's key-frame hairstyle. Without a display the
// rows start an Xvfb server of their own when one is installed, and are skipped (saying why) when
// none can be had.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "HairRenderer.h"
#include "PictureQuality.h"

namespace hs::engine {
class Context;
}

namespace hs::app {

struct BenchOptions;
struct DeviceOptions;

struct WindowRow {
  std::string name;  // window-idle, window-stroke, ...
  std::string phase; // the script's mark
  std::uint64_t frames = 0;
  double medianMs = 0.0, p95Ms = 0.0; // frame time, wall clock from one frame to the next
  double medianGpuMs = 0.0;           // of the frames that drew
  double medianPresentMs = 0.0;       // the present's wall clock (FrameSample::presentMs)
  std::vector<std::pair<std::string, double>> medianPassMs; // each pass's median over the frames that ran it
  double medianLevel = 1.0, lowestLevel = 1.0;
  std::uint64_t strandsDrawn = 0; // median
  // Most of the row's frames drew the density compensation the window measured (DensityCalibration),
  // and the curve its session ended with.
  bool measuredCompensation = false;
  std::optional<CompensationCurve> compensation;
  // Settling: seconds from the phase's first frame to its first at full density (none: never).
  std::optional<double> secondsToFullDensity;
  // The picture at the row's median level against the ribbons at full density: the session's
  // hairstyle at rest from its scene's camera at 1280x720, as many strands drawn, the window's
  // primitive, with the compensation measured there when the row's frames drew one
  // (RenderedFrame::qualityAgainstRibbons). Not for settling, which ends at full density.
  std::optional<PictureQuality> quality;
  std::string target; // what the row is held to
  std::optional<bool> met;
};

struct WindowRows {
  std::vector<WindowRow> rows;
  std::string display; // the X display the sessions ran on, and whether bench started it
  std::string skipped; // why no row ran ("" when they did)
};

// Whether the run has window rows: `--only` names one, or the full run (not --quick) with no --only.
bool wantsWindowRows(const BenchOptions& options);
// Replays the sessions whose rows `options.only` selects (the window makes its own device from
// `device`), then draws each row's level on `context` for its picture quality; prints what it does
// on stderr.
WindowRows measureWindowRows(const BenchOptions& options, const DeviceOptions& device, const engine::Context& context);

} // namespace hs::app
