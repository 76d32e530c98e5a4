#include <filesystem>
#include <iostream>

#include "Commands.h"
#include "Context.h"
#include "DemoScene.h"
#include "RenderedFrame.h"
#include "PreparedScene.h"
#include "PngFile.h"
#include "Scene.h"
#include "SceneFile.h"
#include "VideoEncoder.h"

namespace hs::app {

namespace {

// One of the demo's animations: OUT/`folder`, at half the scene camera's size unless --size says,
// and OUT/`folder`.mp4 beside it when ffmpeg is installed.
PlayOptions animationOptions(const DemoOptions& options, const char* folder, std::optional<std::uint32_t> frames,
                             const compute::Scene& scene) {
  PlayOptions play;
  play.outDir = options.outDir / folder;
  if (findFfmpeg()) play.video = options.outDir / (std::string(folder) + ".mp4");
  play.frames = frames;
  play.picture = options.picture;
  play.picture.size = options.picture.size.value_or(glm::uvec2(static_cast<unsigned>(scene.render.camera.width / 2),
                                                               static_cast<unsigned>(scene.render.camera.height / 2)));
  return play;
}

} // namespace

int runDemo(const DemoOptions& options, const DeviceOptions& device) {
  compute::Scene scene = compute::makeDemoScene();
  std::error_code error;
  std::filesystem::create_directories(options.outDir, error);
  if (error) throw std::runtime_error(options.outDir.string() + ": cannot create folder: " + error.message());
  if (options.sceneOut) {
    compute::saveScene(scene, *options.sceneOut);
    std::cout << "scene: " << options.sceneOut->string() << "\n";
  }

  // The demo camera first, then the sides and back, so the whole sketched hairstyle is seen.
  struct View {
    const char* name;
    float azimuth;
    float elevation;
  };
  const View views[] = {{"front", 0.0f, 0.0f}, {"left", -90.0f, 8.0f}, {"back", 180.0f, 12.0f}, {"right", 90.0f, 8.0f}};
  std::vector<RenderView> shots;
  for (const View& view : views) {
    const compute::Camera& c = scene.render.camera;
    compute::Camera camera = c;
    if (view.azimuth != 0.0f || view.elevation != 0.0f)
      camera = compute::orbitCamera(c.target, glm::length(c.eye - c.target), view.azimuth, view.elevation, c.width,
                                    c.height, c.fovYDegrees);
    shots.push_back({camera, options.outDir / (std::string("demo-") + view.name + ".png")});
  }
  compute::PreparedScene prepared = compute::prepareScene(scene, "built-in demo");
  engine::Context context = makeContext(device);
  printSummary(context, prepared);
  renderViews(context, prepared, scene, shots, options.picture, device.maxBindingBytes());
  if (options.frames > 0) {
    // The animation: at rest, a gust blows through, the hair settles (half size by default).
    playScene(context, prepared, scene, animationOptions(options, "animation", options.frames, scene),
              device.maxBindingBytes());
  }
  if (options.keyFrameFrames.value_or(1) > 0) {
    // The key-frame animation: the fringe re-sketched, the hair growing, a new hairstyle.
    const compute::Scene keyScene = compute::makeDemoKeyFrameScene();
    if (options.sceneOut) {
      std::filesystem::path keyOut = *options.sceneOut;
      keyOut.replace_filename(keyOut.stem().string() + "-keyframes" + keyOut.extension().string());
      compute::saveScene(keyScene, keyOut);
      std::cout << "scene: " << keyOut.string() << "\n";
    }
    compute::PreparedScene keyPrepared = compute::prepareScene(keyScene, "built-in key-frame demo");
    printSummary(context, keyPrepared);
    playScene(context, keyPrepared, keyScene, animationOptions(options, "keyframes", options.keyFrameFrames, keyScene),
              device.maxBindingBytes());
  }
  return 0;
}

} // namespace hs::app
