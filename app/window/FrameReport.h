// The window's frames measured, phase by phase (`sketch --frame-report`, the phases named by a
// script's "mark" events): for each, the frame time's median and 95th percentile (wall clock, from
// one frame to the next, presentation included), the GPU time of the frames that drew and its
// median per pass, and the strand level of detail they were drawn at. scripts/bench_window.sh replays the demo hairstyle
// through it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "HairRenderer.h"

namespace hs::app {

struct FrameSample {
  std::string phase;
  double frameMs = 0.0;  // since the frame before
  double gpuMs = 0.0;    // 0 for a frame that only presented the kept picture
  std::vector<std::pair<std::string, double>> passMs; // the GPU time by pass of a frame that drew
  float level = 1.0f;
  std::uint64_t strandsDrawn = 0;
  // Wall clock of the present (recording, submitting and waiting for the frame's GPU work, the
  // copy into the swapchain image, the panels' draw and the presentation); the rest of the frame
  // (input, the live wisp, the panels' layout) is frameMs - presentMs.
  double presentMs = 0.0;
  // Below full density: the strands drawn as wide as the window measured (DensityCalibration), not
  // the unmeasured pixel per strand.
  bool measuredCompensation = false;
};

struct PhaseSummary {
  std::string phase;
  std::size_t frames = 0;
  double medianMs = 0.0, p95Ms = 0.0; // frame time
  double medianGpuMs = 0.0;           // of the frames that drew
  double medianPresentMs = 0.0;       // FrameSample::presentMs
  double medianRestMs = 0.0;          // frameMs - presentMs
  std::vector<std::pair<std::string, double>> medianPassMs; // each pass's median over the frames that ran it
  double medianLevel = 1.0, lowestLevel = 1.0;
  std::uint64_t medianStrandsDrawn = 0;
  std::size_t measuredCompensationFrames = 0; // FrameSample::measuredCompensation
};

class FrameReport {
public:
  void add(FrameSample sample) { mSamples.push_back(std::move(sample)); }
  // The density compensation the window drew with at the end (its curve, written with the report
  // so that a picture of its levels can be drawn as the window drew them).
  void setCompensation(std::optional<CompensationCurve> curve) { mCompensation = std::move(curve); }
  // The phases in the order they first came; a phase's first frame (it includes the switch to it)
  // is left out when it has others.
  std::vector<PhaseSummary> summary() const;
  void print(std::ostream& out) const;
  // JSON {"phases": [...], "frames": [...]}, written atomically.
  void write(const std::filesystem::path& path) const;

private:
  std::vector<FrameSample> mSamples;
  std::optional<CompensationCurve> mCompensation;
};

// A curve as FrameReport::write writes it, and back (std::runtime_error naming what is missing).
nlohmann::json compensationJson(const std::optional<CompensationCurve>& curve);
std::optional<CompensationCurve> compensationFromJson(const nlohmann::json& j);

} // namespace hs::app
