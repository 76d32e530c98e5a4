#include "AnimationExport.h"

#include <iostream>
#include <stdexcept>

#include "Context.h"
#include "Interrupt.h"
#include "CyHairFile.h"
#include "RenderedFrame.h"
#include "PreparedScene.h"
#include "Scene.h"
#include "SceneFile.h"
#include "UsdExport.h"

namespace hs::app {

int runUsdAnimationExport(const ExportOptions& options, const DeviceOptions& device) {
  if (options.format != "usd")
    throw std::invalid_argument("--frames: expected --format usd (a cyHair file holds one frame; use --frame N)");
  if (options.frame) throw std::invalid_argument("--frames and --frame: expected one of them, got both");
  const std::uint32_t frameCount = *options.frames;
  const compute::Scene scene = compute::loadScene(options.scene);
  engine::Context context = makeContext(device);
  compute::PreparedScene prepared = prepareForAnimation(scene, options.scene.string());
  printSummary(context, prepared);
  RenderedFrame frame(context, prepared, scene, std::nullopt, true, device.maxBindingBytes());
  RenderStyle style; // nothing is drawn
  std::vector<compute::StrandSet> frames;
  frames.reserve(frameCount);
  for (std::uint32_t f = 0; f < frameCount; ++f) {
    stopIfInterrupted("at frame " + std::to_string(f) + " of " + std::to_string(frameCount) + "; " +
                      options.out.string() + " was not written");
    frame.runAnimationFrame(f, scene.render.camera, style);
    frames.push_back(options.points == "control" ? frame.readControlPoints() : frame.readStrands());
    printProgress(f + 1, frameCount);
  }
  endProgress();
  compute::writeUsda(frames, options.out,
                     {scene.physics.frameRate, 1.0, "hairsketch export of " + options.scene.filename().string()});
  std::cout << "strands: " << options.out.string() << " (USD, " << options.points << " points, "
            << frames.front().pointCounts.size() << " strands, " << frames.front().points.size() << " points, "
            << frameCount << " frames at " << scene.physics.frameRate << " fps)\n";
  return 0;
}

} // namespace hs::app
