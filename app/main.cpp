// hairsketch: sketch hair on a 3D head, form it and animate it on the GPU. Subcommands render,
// export, play, demo and info; see --help of each.
#include <exception>
#include <iostream>

#include <CLI/CLI.hpp>

#include "Commands.h"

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
  exportCmd->add_option("--format", exportOptions.format, "Output format: hair (cyHair)")->default_val("hair");
  exportCmd->add_option("--out,-o", exportOptions.out, "File to write")->required();
  std::int64_t exportFrame = -1;
  exportCmd->add_option("--frame", exportFrame, "Animation frame to export, simulated from rest (default: at rest)");

  PlayOptions play;
  auto* playCmd = app.add_subcommand("play", "Simulate a scene's physics and render the frames to PNG files");
  playCmd->add_option("scene", play.scene, "Scene file (JSON)")->required();
  playCmd->add_option("--frames", play.frames, "Number of frames")->default_val(120);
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

  InfoOptions info;
  auto* infoCmd = app.add_subcommand("info", "Describe a scene: wisps, strands, points, head");
  infoCmd->add_option("scene", info.scene, "Scene file (JSON)")->required();
  infoCmd->add_flag("--json", info.json, "Print JSON");

  CLI11_PARSE(app, argc, argv);
  try {
    if (*renderCmd) {
      if (!size.empty()) render.size = parseSize(size);
      return runRender(render, device);
    }
    if (*exportCmd) {
      if (exportFrame < -1 || exportFrame > 100000)
        throw std::invalid_argument("--frame: expected an integer in [0, 100000], got " + std::to_string(exportFrame));
      if (exportFrame >= 0) exportOptions.frame = static_cast<std::uint32_t>(exportFrame);
      return runExport(exportOptions, device);
    }
    if (*playCmd) {
      if (!size.empty()) play.size = parseSize(size);
      if (!video.empty()) play.video = video;
      return runPlay(play, device);
    }
    if (*infoCmd) return runInfo(info);
    if (!sceneOut.empty()) demo.sceneOut = sceneOut;
    if (!size.empty()) demo.size = parseSize(size);
    // No subcommand: the demo, headless (a later version opens a window when there is a display).
    return runDemo(demo, device);
  } catch (const std::exception& e) {
    std::cerr << "hairsketch: error: " << e.what() << "\n";
    return 1;
  }
}
