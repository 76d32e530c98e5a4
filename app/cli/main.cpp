// hairsketch: sketch hair on a 3D head, form it and animate it on the GPU. Subcommands render,
// export, play, demo, sketch, info, import, bench and soak; see --help of each.
#include <array>
#include <exception>
#include <filesystem>
#include <iostream>
#include <new>
#include <string>

#include <CLI/CLI.hpp>

#include "Bench.h"
#include "Commands.h"
#include "DesktopApp.h"
#include "ImportCommand.h"
#include "Interrupt.h"
#include "Soak.h"
#include "UpAxis.h"

namespace {

// A strand count of at least 1, or std::invalid_argument naming the option, what it takes (`words`
// besides a count) and the text.
std::uint64_t parseStrandCount(const char* option, const char* words, const std::string& text) {
  std::size_t used = 0;
  long long n = -1;
  try {
    n = std::stoll(text, &used);
  } catch (const std::exception&) {
  }
  if (n < 1 || used != text.size())
    throw std::invalid_argument(std::string(option) + ": expected " + words + " or a strand count of at least 1, got \"" +
                                text + "\"");
  return static_cast<std::uint64_t>(n);
}

// Every integer option is read as plain decimal digits, a minus sign first only where the option
// is signed: CLI11 alone also takes "0x10" (16), "+5" and " 5".
void requireDecimalIntegers(CLI::App& app) {
  for (CLI::App* cmd : app.get_subcommands({})) requireDecimalIntegers(*cmd);
  for (CLI::Option* option : app.get_options()) {
    const std::string type = option->get_type_name();
    if (type != "INT" && type != "UINT") continue;
    const bool signedOption = type == "INT";
    option->check(CLI::Validator(
        [signedOption](std::string& text) -> std::string {
          const std::size_t digits = signedOption && !text.empty() && text[0] == '-' ? 1 : 0;
          const bool decimal = text.size() > digits && text.size() <= digits + 18 &&
                               text.find_first_not_of("0123456789", digits) == std::string::npos;
          return decimal ? std::string() : "expected a decimal integer, got \"" + text + "\"";
        },
        signedOption ? "INTEGER" : "COUNT"));
  }
}

} // namespace

int main(int argc, char** argv) {
  using namespace hs::app;
  CLI::App app{"hairsketch: sketch hair on a 3D head and form every strand on the GPU (Vulkan compute)"};
  app.require_subcommand(0, 1);
  DeviceOptions device;
  app.add_option("--device", device.device, "Vulkan device name substring (default: $HAIRSKETCH_DEVICE, else the best GPU, else lavapipe)");
  app.add_flag("--validation", device.validation, "Enable the Khronos validation layer");

  std::string size;
  RenderOptions render;
  auto* renderCmd = app.add_subcommand("render", "Render a scene to a PNG picture");
  renderCmd->add_option("scene", render.scene, "Scene file (JSON)")->required();
  renderCmd->add_option("--out,-o", render.out, "PNG file to write")->required();
  renderCmd->add_option("--size", size, "Picture size WIDTHxHEIGHT (default: the scene's camera)");

  ExportOptions exportOptions;
  auto* exportCmd = app.add_subcommand("export", "Write every expanded strand of a scene to a file");
  exportCmd->add_option("scene", exportOptions.scene, "Scene file (JSON)")->required();
  exportCmd->add_option("--format", exportOptions.format, "Output format: hair (cyHair) or usd (USD text, .usda)")->default_val("hair");
  exportCmd->add_option("--points", exportOptions.points, "render (spline-expanded points) or control (every strand's control points)")->default_val("render");
  std::int64_t exportFrames = -1;
  exportCmd->add_option("--frames", exportFrames, "USD: simulate and write frames 0 .. N-1 as time samples");
  exportCmd->add_option("--out,-o", exportOptions.out, "File to write")->required();
  std::int64_t exportFrame = -1;
  exportCmd->add_option("--frame", exportFrame, "Animation frame to export, simulated from rest (default: at rest)");

  PlayOptions play;
  auto* playCmd = app.add_subcommand("play", "Simulate a scene's physics and render the frames to PNG files");
  playCmd->add_option("scene", play.scene, "Scene file (JSON)")->required();
  std::int64_t playFrames = -1;
  playCmd->add_option("--frames", playFrames, "Number of frames (default: the whole key-frame timeline, else 120)");
  playCmd->add_option("--out,-o", play.outDir, "Folder for frame-00000.png ...")->required();
  playCmd->add_option("--size", size, "Picture size WIDTHxHEIGHT (default: the scene's camera)");
  std::string video;
  playCmd->add_option("--video", video, "Also encode the frames to this MP4 file (needs ffmpeg)");
  playCmd->add_flag("--show-field", play.showField, "Draw the GSFS force field as arrows over every frame (debug)");

  DemoOptions demo;
  std::string sceneOut;
  auto* demoCmd = app.add_subcommand("demo", "Render the built-in head with its built-in sketched hairstyle");
  demoCmd->add_option("--out,-o", demo.outDir, "Folder for the pictures")->default_val("hairsketch-demo");
  demoCmd->add_option("--scene-out", sceneOut, "Also write the demo's scene (JSON) to this file");
  demoCmd->add_option("--size", size, "Picture size WIDTHxHEIGHT (default 1280x720)");
  demoCmd->add_option("--frames", demo.frames, "Animation frames written to OUT/animation (0: stills only)")->default_val(48);
  std::int64_t demoKeyFrames = -1;
  demoCmd->add_option("--key-frames", demoKeyFrames,
                      "Key-frame animation frames written to OUT/keyframes (default: the whole timeline; 0: none)");

  ImportOptions importOptions;
  std::string importUp = "y";
  auto* importCmd = app.add_subcommand("import", "Turn a groom (.hair, .data) into a scene of wisps on a head (.obj, .ply)");
  importCmd->add_option("groom", importOptions.groom, "Groom file: cyHair .hair or USC-HairSalon .data")->required();
  importCmd->add_option("--head", importOptions.head, "Head mesh (.obj or .ply) in the groom's units and axes")->required();
  importCmd->add_option("--out,-o", importOptions.out, "Scene file (JSON) to write")->required();
  importCmd->add_option("--scale", importOptions.groomOptions.scale, "File units to metres (0.001 for millimetres)")->default_val(1.0f);
  importCmd->add_option("--up", importUp, "The files' up axis: x, y, z, -x, -y or -z")->default_val("y");
  std::string importFront;
  importCmd->add_option("--front", importFront, "The files' front axis, where the face looks (default: z for y or x up, -y for z up)");
  importCmd->add_option("--cluster-radius", importOptions.groomOptions.clusterRadius, "Roots this close (metres) form one wisp")->default_val(0.01f);
  importCmd->add_option("--root-tolerance", importOptions.groomOptions.rootTolerance, "Roots this close to the head (metres) stay exactly where they are")->default_val(0.002f);
  importCmd->add_option("--max-root-distance", importOptions.groomOptions.maxRootDistance, "Strands rooted farther from the head (metres) are skipped")->default_val(0.02f);

  DesktopOptions desktop;
  std::string script, recovery;
  auto* sketchCmd = app.add_subcommand("sketch", "Open the sketching window (needs a display)");
  sketchCmd->add_option("scene", desktop.scene, "Scene file to open (default: the demo hairstyle)");
  sketchCmd->add_flag("--blank", desktop.blank, "Start with a bare head");
  sketchCmd->add_option("--script", script, "Replay an input script (JSON, docs/desktop.md), then quit");
  sketchCmd->add_option("--recovery", recovery, "Recovery file for unsaved work (default: beside the scene)");
  sketchCmd->add_flag("--recover", desktop.recover, "Open the recovery file's unsaved work");
  sketchCmd->add_option("--tablet", desktop.tablet,
                        "Pen input: auto, hidraw, hidraw:/dev/hidrawN, usb, replay:FILE.hsrec or none (docs/tablet.md)")
      ->default_val("auto");
  std::string recordTablet;
  sketchCmd->add_option("--record-tablet", recordTablet, "Record the tablet's raw reports to this file (.hsrec)");
  sketchCmd->add_option("--size", size, "Window size WIDTHxHEIGHT (default 1280x720)");
  std::string sketchLod;
  sketchCmd->add_option("--lod", sketchLod,
                        "Strands drawn: auto (default; hold --fps while the picture moves, full density once it "
                        "stops; a --script at full density), full, or N");
  sketchCmd->add_option("--fps", desktop.fps, "The frame rate --lod auto holds (default 30)");
  std::string frameReport;
  sketchCmd->add_option("--frame-report", frameReport,
                        "Write every frame's time and level of detail, by the script's marked phases, to this JSON file");
  bool noVsync = false;
  sketchCmd->add_flag("--no-vsync", noVsync, "Present as fast as frames are made");
  sketchCmd->add_option("--samples", desktop.samples, "Samples per pixel: 1, 2, 4 or 8 (default: 8 on a GPU, 1 on a CPU device)")
      ->check(CLI::IsMember({1u, 2u, 4u, 8u}));
  bool demoHeadless = false;
  demoCmd->add_flag("--headless", demoHeadless, "Write the pictures even when a display is present");

  InfoOptions info;
  auto* infoCmd = app.add_subcommand("info", "Describe a scene: wisps, strands, points, head");
  infoCmd->add_option("scene", info.scene, "Scene file (JSON)")->required();
  infoCmd->add_flag("--json", info.json, "Print JSON");

  BenchOptions bench;
  std::string benchJson, benchCsv, benchPlot;
  std::uint32_t benchSubSteps = 0, benchIterations = 0, benchSamples = 0, benchMaxBinding = 0, benchWorkgroup = 0;
  SoakOptions soak;
  auto* soakCmd = app.add_subcommand(
      "soak", "Simulate the demo hairstyle for a long time under random gusts and turning winds, checking it as it goes");
  soakCmd->add_option("--sub-steps", soak.subSteps, "Physics sub-steps per mode (default 100000)");
  soakCmd->add_option("--sub-steps-per-frame", soak.subStepsPerFrame, "Sub-steps per frame (default 16)");
  soakCmd->add_option("--check-every", soak.checkEvery, "Frames between checks (default 25)");
  soakCmd->add_option("--modes", soak.modes, "skeleton, full (every strand simulated) or both (default)");
  soakCmd->add_option("--seed", soak.seed, "Seed of the gusts and winds (default 2008)");
  soakCmd->add_option("--full-strands", soak.fullStrands,
                      "Strands in full-strand mode, the demo's wisps thinned to about this many (default 1000; 0: all)");

  auto* benchCmd = app.add_subcommand("bench", "Measure every per-frame pass over a sweep of hairstyles (docs/performance.md)");
  benchCmd->add_flag("--quick", bench.quick, "The smallest rows and few frames (seconds; what CI runs)");
  benchCmd->add_option("--json", benchJson, "Also write the run as JSON to this file");
  benchCmd->add_option("--csv", benchCsv, "Also write the run as CSV (one line per row and pass)");
  benchCmd->add_option("--plot", benchPlot, "Also draw GPU time against strand count as SVG");
  benchCmd->add_option("--frames", bench.frames, "Measured frames per row (default 10, quick 3)");
  benchCmd->add_option("--warmup", bench.warmup, "Frames before measuring (default 3, quick 1)");
  benchCmd->add_option("--cpu-frames", bench.cpuFrames, "CPU reference frames per row (default 3, quick 1)");
  benchCmd->add_option("--threads", bench.threads, "CPU reference threads (default: every hardware thread)");
  benchCmd->add_flag("--no-cpu", bench.noCpu, "Skip the CPU reference baseline");
  benchCmd->add_option("--only", bench.only, "Only rows whose name contains this (table1, render, strands, points, full, window, ...)");
  benchCmd->add_option("--strands", bench.strands, "Strand counts of the strand sweep (default 1000 10000 100000 1000000)")
      ->delimiter(',');
  benchCmd->add_option("--sub-steps", benchSubSteps, "Variant: physics sub-steps per frame (default: the scene's 4)");
  benchCmd->add_option("--iterations", benchIterations, "Variant: length-constraint sweeps per step (default: the scene's 4)");
  benchCmd->add_option("--samples", benchSamples, "Variant: render points per control-point segment (default 4)");
  benchCmd->add_option("--workgroup-size", benchWorkgroup, "Variant: invocations per workgroup of every hair kernel (default 64)");
  benchCmd->add_option("--collision", bench.collision,
                       "Variant: render points' head collision, sample (every point; default), bound (separate pass: points the slope bound clears skip) or control (only the control points)");
  benchCmd->add_option("--line-tolerance", bench.lineTolerance,
                       "Variant: lines leave out render points within this many pixels of the strip drawn (default 0.5; 0: every point)");
  benchCmd->add_option("--line-occlusion", bench.lineOcclusion,
                       "Variant: lines leave out the segments the head hides, on (default) or off (drawn, for the depth test to hide)");
  benchCmd->add_option("--formation", bench.formation,
                       "Variant: strand formation, separate (four passes) or fused (one pass; default)");
  benchCmd->add_option("--max-binding-mib", benchMaxBinding,
                       "Variant: split hair into batches of at most this many MiB per binding (default: the device limit)");

  // How strands are drawn, in every command that draws them.
  const std::array pictureCommands{renderCmd, playCmd, demoCmd, sketchCmd, benchCmd};
  std::string primitiveName;
  for (CLI::App* cmd : pictureCommands)
    cmd->add_option("--strand-primitive", primitiveName,
                    "Strands drawn as ribbon, line or compute (default: line on a CPU device, ribbon on a GPU)");
  // The strand level of detail of the pictures of a command that writes them.
  const std::array lodCommands{renderCmd, playCmd, demoCmd};
  std::string lod;
  for (CLI::App* cmd : lodCommands)
    cmd->add_option("--lod", lod,
                    "Strands drawn: full (default) or N, a prefix of every wisp's level-of-detail order drawn wider "
                    "so the hair covers what the whole hairstyle would");

  // Per-pass GPU times of the commands that print GPU times (bench and the window have their own).
  bool passTimes = false;
  for (CLI::App* cmd : {renderCmd, exportCmd, playCmd, demoCmd})
    cmd->add_flag("--pass-times", passTimes,
                  "A GPU timestamp after every pass, each pass's time printed (default: the frame's only)");

  // Hair past one storage binding is split into batches; a smaller limit forces batches (tests).
  const std::array batchedCommands{renderCmd, exportCmd, playCmd, sketchCmd};
  std::int64_t maxBindingMiB = 0;
  for (CLI::App* cmd : batchedCommands)
    cmd->add_option("--max-binding-mib", maxBindingMiB,
                    "Split the hair into batches of at most this many MiB per storage binding (default: the device limit)");

  requireDecimalIntegers(app);
  CLI11_PARSE(app, argc, argv);
  watchInterrupts();
  try {
    for (CLI::App* cmd : batchedCommands) {
      if (!*cmd || !cmd->count("--max-binding-mib")) continue;
      if (maxBindingMiB < 1 || maxBindingMiB > 4096)
        throw std::invalid_argument("--max-binding-mib: expected an integer in [1, 4096], got " +
                                    std::to_string(maxBindingMiB));
      device.maxBindingMiB = static_cast<std::uint32_t>(maxBindingMiB);
    }
    std::optional<StrandPrimitive> primitive;
    if (!primitiveName.empty()) {
      primitive = parseStrandPrimitive(primitiveName);
      if (!primitive)
        throw std::invalid_argument("--strand-primitive: expected ribbon, line or compute, got \"" + primitiveName + "\"");
    }
    render.picture.passTimes = play.picture.passTimes = demo.picture.passTimes = exportOptions.passTimes = passTimes;
    render.picture.primitive = play.picture.primitive = demo.picture.primitive = desktop.primitive =
        bench.primitive = primitive;
    if (!lod.empty() && lod != "full")
      render.picture.lodStrands = play.picture.lodStrands = demo.picture.lodStrands = parseStrandCount("--lod", "full", lod);
    if (!sketchLod.empty()) {
      if (sketchLod != "auto" && sketchLod != "full") parseStrandCount("--lod", "auto, full", sketchLod);
      desktop.lod = sketchLod;
    }
    if (*renderCmd) {
      if (!size.empty()) render.picture.size = parseSize(size);
      return runRender(render, device);
    }
    if (*exportCmd) {
      if (exportCmd->count("--frame")) {
        if (exportFrame < 0 || exportFrame > 100000)
          throw std::invalid_argument("--frame: expected an integer in [0, 100000], got " + std::to_string(exportFrame));
        exportOptions.frame = static_cast<std::uint32_t>(exportFrame);
      }
      if (exportCmd->count("--frames")) {
        if (exportFrames < 1 || exportFrames > 100000)
          throw std::invalid_argument("--frames: expected an integer in [1, 100000], got " + std::to_string(exportFrames));
        exportOptions.frames = static_cast<std::uint32_t>(exportFrames);
      }
      return runExport(exportOptions, device);
    }
    if (*playCmd) {
      if (!size.empty()) play.picture.size = parseSize(size);
      if (!video.empty()) play.video = video;
      if (playCmd->count("--frames")) {
        if (playFrames < 1 || playFrames > 100000)
          throw std::invalid_argument("--frames: expected an integer in [1, 100000], got " + std::to_string(playFrames));
        play.frames = static_cast<std::uint32_t>(playFrames);
      }
      return runPlay(play, device);
    }
    if (*benchCmd) {
      for (const char* name : {"--frames", "--warmup", "--cpu-frames", "--threads"})
        if (benchCmd->count(name) && benchCmd->get_option(name)->as<std::uint32_t>() == 0)
          throw std::invalid_argument(std::string(name) + ": expected at least 1, got 0");
      if (!benchJson.empty()) bench.json = benchJson;
      if (!benchCsv.empty()) bench.csv = benchCsv;
      if (!benchPlot.empty()) bench.plot = benchPlot;
      if (benchCmd->count("--sub-steps")) bench.subSteps = benchSubSteps;
      if (benchCmd->count("--iterations")) bench.iterations = benchIterations;
      if (benchCmd->count("--samples")) bench.samplesPerSegment = benchSamples;
      if (benchCmd->count("--max-binding-mib")) bench.maxBindingMiB = benchMaxBinding;
      if (benchCmd->count("--workgroup-size")) bench.workgroupSize = benchWorkgroup;
      return runBench(bench, device);
    }
    if (*infoCmd) return runInfo(info);
    if (*soakCmd) return runSoak(soak, device);
    if (*importCmd) {
      const auto up = hs::compute::parseAxis(importUp);
      if (!up) throw std::invalid_argument("--up: expected x, y, z, -x, -y or -z, got \"" + importUp + "\"");
      importOptions.groomOptions.up = *up;
      if (!importFront.empty()) {
        const auto front = hs::compute::parseAxis(importFront);
        if (!front || glm::dot(*front, *up) != 0.0f)
          throw std::invalid_argument("--front: expected x, y, z, -x, -y or -z, perpendicular to --up, got \"" + importFront + "\"");
        importOptions.groomOptions.front = *front;
      }
      return runImport(importOptions);
    }
    if (!sceneOut.empty()) demo.sceneOut = sceneOut;
    if (demoCmd->count("--key-frames")) {
      if (demoKeyFrames < 0 || demoKeyFrames > 100000)
        throw std::invalid_argument("--key-frames: expected an integer in [0, 100000], got " + std::to_string(demoKeyFrames));
      demo.keyFrameFrames = static_cast<std::uint32_t>(demoKeyFrames);
    }
    if (!size.empty()) demo.picture.size = parseSize(size);
    if (*sketchCmd || (!demoHeadless && displayAvailable())) {
      // The window: `sketch`, or the demo (and no subcommand) when there is a display.
      if (!*sketchCmd) desktop.scene.reset();
      if (!size.empty()) desktop.size = parseSize(size);
      if (!script.empty()) desktop.script = script;
      if (!recovery.empty()) desktop.recovery = recovery;
      if (!recordTablet.empty()) desktop.recordTablet = recordTablet;
      desktop.vsync = !noVsync;
      if (!frameReport.empty()) desktop.frameReport = frameReport;
      return runDesktop(desktop, device);
    }
    // No subcommand, or demo: headless when there is no display.
    return runDemo(demo, device);
  } catch (const Interrupted& e) {
    std::cerr << "hairsketch: " << e.what() << "\n";
    return 130;
  } catch (const std::bad_alloc&) {
    // Every reader bounds its counts by the file's size and reports its own shortage of memory,
    // naming the file and where; this is what is left (a scene too large to prepare, say), named
    // by the command and the files it was given.
    std::string inputs;
    const auto add = [&inputs](const std::filesystem::path& p) {
      if (!p.empty()) inputs += (inputs.empty() ? " " : ", ") + p.string();
    };
    if (*renderCmd) add(render.scene);
    if (*exportCmd) add(exportOptions.scene);
    if (*playCmd) add(play.scene);
    if (*infoCmd) add(info.scene);
    if (*importCmd) {
      add(importOptions.groom);
      add(importOptions.head);
    }
    if (*sketchCmd) {
      add(desktop.scene.value_or(""));
      add(desktop.script.value_or(""));
    }
    const CLI::App* chosen = app.get_subcommands().empty() ? nullptr : app.get_subcommands().front();
    std::cerr << "hairsketch: error: out of memory (std::bad_alloc) in "
              << (chosen ? "`" + chosen->get_name() + "`" : std::string("the demo"))
              << (inputs.empty() ? std::string() : " with" + inputs) << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "hairsketch: error: " << e.what() << "\n";
    return 1;
  }
}
