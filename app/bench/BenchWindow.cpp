#include "BenchWindow.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <span>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <vector>

#include <nlohmann/json.hpp>

#include "AtomicFile.h"
#include "Bench.h"
#include "DemoScene.h"
#include "DensityCalibration.h"
#include "DesktopApp.h"
#include "DeviceChoice.h"
#include "FrameReport.h"
#include "PreparedScene.h"
#include "RenderedFrame.h"
#include "SceneFile.h"
#include "StrandLevels.h"

extern char** environ;

namespace hs::app {
namespace {

namespace fs = std::filesystem;

// The phases of the two sessions, with their rows' names, in the order they run.
struct Phase {
  const char* mark;
  const char* row;
};
constexpr Phase kSketchPhases[] = {
    {"idle", "window-idle"}, {"stroke", "window-stroke"}, {"orbit", "window-orbit"},
    {"settle", "window-settle"}, {"physics", "window-physics"}};
constexpr Phase kKeyFramePhases[] = {{"keyframes", "window-keyframes"}};

constexpr double kTargetFps = 30.0, kTargetP95Fps = 20.0, kSettleSeconds = 2.0, kCoverageBound = 0.05;
constexpr glm::uvec2 kWindowSize{1280, 720};

bool selects(const std::string& only, std::span<const Phase> phases) {
  for (const Phase& p : phases)
    if (only.empty() || std::string(p.row).find(only) != std::string::npos) return true;
  return false;
}

std::optional<std::string> onPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/bin:/bin");
  for (std::string dir; std::getline(dirs, dir, ':');)
    if (!dir.empty() && ::access((fs::path(dir) / program).c_str(), X_OK) == 0) return (fs::path(dir) / program).string();
  return std::nullopt;
}

// The display the sessions run on: the one set, or an Xvfb server started for them and stopped
// when this goes (DISPLAY restored).
class SessionDisplay {
public:
  SessionDisplay() {
    if (displayAvailable()) {
      mDescription = std::string(std::getenv("DISPLAY") ? std::getenv("DISPLAY") : "wayland") + " (the display set)";
      return;
    }
    const std::optional<std::string> xvfb = onPath("Xvfb");
    if (!xvfb) {
      mSkipped = "no display is set and Xvfb is not installed (Debian: apt-get install xvfb)";
      return;
    }
    // Xvfb picks a free display itself and writes its number to the pipe (-displayfd): no race
    // with another server starting beside it.
    int ready[2];
    if (::pipe(ready) != 0) {
      mSkipped = "no display is set and no pipe could be made to start Xvfb";
      return;
    }
    posix_spawn_file_actions_t files;
    posix_spawn_file_actions_init(&files);
    posix_spawn_file_actions_addopen(&files, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&files, 2, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addclose(&files, ready[0]);
    std::vector<std::string> args{*xvfb, "-displayfd", std::to_string(ready[1]), "-screen", "0", "1920x1080x24",
                                  "-nolisten", "tcp"};
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    const int spawned = posix_spawn(&mServer, xvfb->c_str(), &files, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&files);
    ::close(ready[1]);
    if (spawned != 0) {
      ::close(ready[0]);
      mServer = 0;
      mSkipped = "no display is set and " + *xvfb + " could not be started";
      return;
    }
    std::string number;
    pollfd wait{ready[0], POLLIN, 0};
    char c = 0;
    while (::poll(&wait, 1, 10000) == 1 && ::read(ready[0], &c, 1) == 1 && c != '\n') number += c;
    ::close(ready[0]);
    if (number.empty()) {
      mSkipped = "no display is set and Xvfb gave no display within 10 s";
      return;
    }
    const std::string display = ":" + number;
    const char* before = std::getenv("DISPLAY");
    if (before) mPrevious = before;
    ::setenv("DISPLAY", display.c_str(), 1);
    if (!displayAvailable()) {
      mSkipped = "Xvfb on " + display + " accepts no window with Vulkan";
      return;
    }
    mDescription = display + " (Xvfb, started for the window rows)";
  }
  SessionDisplay(const SessionDisplay&) = delete;
  SessionDisplay& operator=(const SessionDisplay&) = delete;
  ~SessionDisplay() {
    if (!mServer) return;
    ::kill(mServer, SIGTERM);
    int status = 0;
    ::waitpid(mServer, &status, 0);
    if (mPrevious) ::setenv("DISPLAY", mPrevious->c_str(), 1);
    else ::unsetenv("DISPLAY");
  }
  const std::string& skipped() const { return mSkipped; }
  const std::string& description() const { return mDescription; }

private:
  pid_t mServer = 0;
  std::optional<std::string> mPrevious;
  std::string mSkipped, mDescription;
};

// A folder of the sessions' files (scripts, the key-frame scene, reports, the recovery file),
// removed afterwards.
struct ScratchFolder {
  fs::path path;
  ScratchFolder()
      : path(fs::temp_directory_path() / ("hairsketch-bench-window-" + std::to_string(::getpid()))) {
    fs::create_directories(path);
  }
  ~ScratchFolder() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
};

void writeJson(const fs::path& path, const nlohmann::json& j) {
  const std::string text = j.dump() + "\n";
  compute::writeFileAtomically(path, std::as_bytes(std::span<const char>(text.data(), text.size())));
}

// The sketching session, on the demo hairstyle in a 1280x720 window: idle (long enough for the
// window to measure its density compensation, a picture a frame), a stroke across the hairstyle,
// an orbit, the picture settling, physics mode.
nlohmann::json sketchSession() {
  nlohmann::json events = nlohmann::json::array();
  std::uint64_t f = 2;
  const auto mark = [&](const char* name) { events.push_back({{"frame", f}, {"type", "mark"}, {"name", name}}); };
  mark("idle");
  f += 60;
  mark("stroke");
  for (int i = 0; i < 60; ++i, ++f)
    events.push_back({{"frame", f}, {"type", i == 0 ? "down" : i == 59 ? "up" : "move"}, {"x", 560 + 3 * i},
                      {"y", 150 + 2 * i}, {"pressure", 0.6}});
  f += 5;
  mark("orbit");
  events.push_back({{"frame", f}, {"type", "orbit-down"}, {"x", 640}, {"y", 360}});
  for (int i = 0; i < 60; ++i) events.push_back({{"frame", ++f}, {"type", "move"}, {"x", 640 + 6 * (i + 1)}, {"y", 360}});
  events.push_back({{"frame", f + 1}, {"type", "orbit-up"}, {"x", 1000}, {"y", 360}});
  f += 2;
  mark("settle");
  f += 30;
  events.push_back({{"frame", f++}, {"type", "key"}, {"key", "2"}});
  mark("physics");
  f += 90;
  events.push_back({{"frame", f}, {"type", "quit"}});
  return {{"events", events}};
}

// Key-frame playback of the demo's key-frame hairstyle.
nlohmann::json keyFrameSession() {
  return {{"events",
           {{{"frame", 2}, {"type", "key"}, {"key", "3"}},
            {{"frame", 3}, {"type", "mark"}, {"name", "keyframes"}},
            {{"frame", 93}, {"type", "quit"}}}}};
}

// The window's standard output (its frame report, its notes) held back while a session runs.
class QuietOutput {
public:
  QuietOutput() : mPrevious(std::cout.rdbuf(mHeld.rdbuf())) {}
  QuietOutput(const QuietOutput&) = delete;
  QuietOutput& operator=(const QuietOutput&) = delete;
  ~QuietOutput() { std::cout.rdbuf(mPrevious); }

private:
  std::ostringstream mHeld;
  std::streambuf* mPrevious;
};

void readReport(const fs::path& report, std::span<const Phase> phases, const std::string& only,
                std::vector<WindowRow>& out) {
  std::ifstream in(report);
  if (!in) throw std::runtime_error(report.string() + ": the window wrote no frame report");
  const nlohmann::json j = nlohmann::json::parse(in);
  for (const Phase& phase : phases) {
    if (!only.empty() && std::string(phase.row).find(only) == std::string::npos) continue;
    WindowRow row;
    row.name = phase.row;
    row.phase = phase.mark;
    for (const nlohmann::json& p : j.at("phases"))
      if (p.at("phase") == phase.mark) {
        row.frames = p.at("frames").get<std::uint64_t>();
        row.medianMs = p.at("medianMs").get<double>();
        row.p95Ms = p.at("p95Ms").get<double>();
        row.medianGpuMs = p.at("medianGpuMs").get<double>();
        row.medianPresentMs = p.at("medianPresentMs").get<double>();
        row.medianLevel = p.at("medianLevel").get<double>();
        row.lowestLevel = p.at("lowestLevel").get<double>();
        row.strandsDrawn = p.at("medianStrandsDrawn").get<std::uint64_t>();
        row.measuredCompensation = 2 * p.at("measuredCompensationFrames").get<std::uint64_t>() > row.frames;
        if (row.measuredCompensation) row.compensation = compensationFromJson(j.at("compensation"));
        for (const auto& [pass, ms] : p.at("medianPassMs").items()) row.medianPassMs.emplace_back(pass, ms.get<double>());
      }
    if (row.frames == 0) throw std::runtime_error(report.string() + ": no frame of phase \"" + phase.mark + "\"");
    const std::string mark = phase.mark;
    if (mark == "idle") {
      row.target = "full density";
      row.met = row.lowestLevel >= 1.0;
    } else if (mark == "settle") {
      double seconds = 0.0;
      for (const nlohmann::json& f : j.at("frames")) {
        if (f.at("phase") != mark) continue;
        seconds += f.at("frameMs").get<double>() / 1000.0;
        if (f.at("level").get<double>() >= 1.0) {
          row.secondsToFullDensity = seconds;
          break;
        }
      }
      row.target = "full density within 2 s";
      row.met = row.secondsToFullDensity && *row.secondsToFullDensity <= kSettleSeconds;
    } else {
      row.target = ">= 30 fps median, >= 20 fps 95th percentile, coverage within 5 % of the full ribbons'";
      row.met = row.medianMs <= 1000.0 / kTargetFps && row.p95Ms <= 1000.0 / kTargetP95Fps; // and the quality, below
    }
    out.push_back(row);
  }
}

// `scene`'s hairstyle at rest drawn at `row`'s level as the window drew it, from the scene's camera,
// against the ribbons at full density.
PictureQuality qualityAt(const engine::Context& context, const compute::Scene& scene, const WindowRow& row,
                         std::optional<StrandPrimitive> primitive) {
  const std::uint64_t strands = row.strandsDrawn;
  compute::PreparedScene prepared = compute::prepareScene(scene, "the window rows' scene");
  PictureOptions picture{kWindowSize};
  picture.primitive = primitive;
  picture.reducedBelowFull = true; // as the window draws below full density
  RenderedFrame frame(context, prepared, scene, picture, false);
  const RenderStyle style = styleOf(scene);
  frame.run(scene.render.camera, style);
  if (strands < prepared.layout.strandCount()) {
    // The level the window drew: a measured one with the widths the window measured, else as many
    // strands.
    if (row.measuredCompensation && row.compensation) {
      frame.renderer()->setCompensation(row.compensation);
      frame.setLevel(measuredLevelFor(*row.compensation, static_cast<float>(row.medianLevel)));
    } else {
      frame.setLevel(compute::levelFraction(strands, prepared.layout.strandCount()));
    }
    frame.run(scene.render.camera, style);
  }
  return frame.qualityAgainstRibbons(prepared, scene.render.camera, style);
}

// Each row's picture quality at its level, and the moving rows' targets with it.
void judgeQuality(const engine::Context& context, std::optional<StrandPrimitive> primitive,
                  std::vector<WindowRow>& rows) {
  std::optional<compute::Scene> sketch, keys;
  std::map<std::tuple<bool, std::uint64_t, bool>, PictureQuality> drawn; // (key frames, strands, measured)
  for (WindowRow& row : rows) {
    if (row.phase == "settle") continue;
    const bool keyFrames = row.phase == "keyframes";
    std::optional<compute::Scene>& scene = keyFrames ? keys : sketch;
    if (!scene) scene = keyFrames ? compute::makeDemoKeyFrameScene() : compute::makeDemoScene();
    const auto key = std::make_tuple(keyFrames, row.strandsDrawn, row.measuredCompensation);
    if (!drawn.count(key)) {
      std::cerr << "bench: the picture at " << row.strandsDrawn << " strands ("
                << (row.measuredCompensation ? "the compensation measured, " : "") << row.name << ")\n";
      drawn.emplace(key, qualityAt(context, *scene, row, primitive));
    }
    row.quality = drawn.at(key);
    if (row.phase != "idle" && row.met) *row.met = *row.met && std::abs(row.quality->coverageError()) <= kCoverageBound;
  }
}

} // namespace

bool wantsWindowRows(const BenchOptions& options) {
  if (options.only.empty()) return !options.quick;
  return selects(options.only, kSketchPhases) || selects(options.only, kKeyFramePhases);
}

WindowRows measureWindowRows(const BenchOptions& options, const DeviceOptions& device, const engine::Context& context) {
  WindowRows result;
  const SessionDisplay display;
  if (!display.skipped().empty()) {
    result.skipped = display.skipped();
    return result;
  }
  result.display = display.description();
  const ScratchFolder scratch;
  DesktopOptions desktop;
  desktop.size = kWindowSize;
  desktop.tablet = "none";
  desktop.vsync = false;
  desktop.lod = "auto";
  desktop.fps = kTargetFps;
  desktop.primitive = options.primitive;
  desktop.recovery = scratch.path / "recovery.json";
  const auto session = [&](const char* name, std::optional<fs::path> scene, const nlohmann::json& script,
                           std::span<const Phase> phases) {
    if (!selects(options.only, phases)) return;
    std::cerr << "bench: window session \"" << name << "\" on " << result.display << "\n";
    desktop.scene = std::move(scene);
    desktop.script = scratch.path / (std::string(name) + ".json");
    desktop.frameReport = scratch.path / (std::string(name) + "-report.json");
    writeJson(*desktop.script, script);
    int code = 0;
    {
      const QuietOutput quiet;
      code = runDesktop(desktop, device);
    }
    if (code != 0) throw std::runtime_error("bench: the window session \"" + std::string(name) + "\" ended with exit code " +
                                            std::to_string(code));
    readReport(*desktop.frameReport, phases, options.only, result.rows);
  };
  session("sketch", std::nullopt, sketchSession(), kSketchPhases);
  if (selects(options.only, kKeyFramePhases)) {
    const fs::path keys = scratch.path / "demo-keyframes.json";
    compute::saveScene(compute::makeDemoKeyFrameScene(), keys);
    session("keyframes", keys, keyFrameSession(), kKeyFramePhases);
  }
  judgeQuality(context, options.primitive, result.rows);
  return result;
}

} // namespace hs::app
