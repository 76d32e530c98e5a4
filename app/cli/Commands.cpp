#include "Commands.h"

#include <algorithm>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <map>
#include <numeric>
#include <sstream>

#include <nlohmann/json.hpp>

#include "AnimationExport.h"
#include "Context.h"
#include "CyHairFile.h"
#include "DensityCalibration.h"
#include "Interrupt.h"
#include "RenderedFrame.h"
#include "PngFile.h"
#include "PreparedScene.h"
#include "Scene.h"
#include "SceneFile.h"
#include "Thousands.h"
#include "UsdExport.h"
#include "VideoEncoder.h"

namespace hs::app {

void printSummary(const engine::Context& context, const compute::PreparedScene& scene) {
  std::cout << "device: " << context.deviceName() << " (" << context.driverName() << ")\n";
  for (const auto& candidate : context.deviceReport())
    if (!candidate.chosen) std::cout << "  also found: " << candidate.name << ": " << candidate.verdict << "\n";
  std::cout << "head: " << scene.head->description() << "\n";
  std::cout << "hair: " << scene.layout.wispCount() << " wisps, " << withThousands(scene.layout.strandCount())
            << " strands, " << withThousands(scene.layout.strandPointCount) << " control points, "
            << withThousands(scene.layout.renderPointCount) << " render points\n";
}

namespace {

// Hair past one storage binding is drawn in batches; say how many.
void printBatches(const RenderedFrame& frame) {
  const std::size_t batches = frame.frame().batches().size();
  if (batches > 1) std::cout << "batches: " << batches << " (the hair is split to fit the storage binding limit)\n";
}

// The density compensation measured for pictures below full density (DensityCalibration), said.
CompensationCurve announced(CompensationCurve curve) {
  std::cout << "density compensation: measured,";
  for (std::size_t i = 0; i < curve.levels.size(); ++i)
    std::cout << (i ? ", " : " ") << curve.pixels[i] << " px at " << std::setprecision(3) << 100.0 * curve.levels[i] << " %";
  std::cout << (curve.levels.empty() ? " no hair on screen\n" : "\n");
  std::cout << std::setprecision(6);
  return curve;
}

// A still at a level: the hairstyle formed and drawn, then its compensation measured from `camera`.
void measureCompensationFor(RenderedFrame& frame, const compute::PreparedScene& prepared, const compute::Scene& scene,
                            const compute::Camera& camera) {
  const RenderStyle style = styleOf(scene);
  frame.run(camera, style);
  frame.renderer()->setCompensation(announced(measureCompensation(frame, prepared, camera, style)));
}

// Each pass's GPU time with their total, or (without --pass-times) the frame's alone.
void printPassTimes(const std::vector<engine::PassTime>& times) {
  if (times.size() == 1 && times.front().name == RenderedFrame::kFrameTime) {
    std::cout << "GPU time: " << std::fixed << std::setprecision(3) << times.front().milliseconds
              << " ms a frame (--pass-times: each pass's)\n";
    std::cout.unsetf(std::ios::floatfield);
    return;
  }
  double total = 0.0;
  std::cout << "GPU time per pass:\n";
  for (const auto& t : times) {
    std::cout << "  " << std::left << std::setw(18) << t.name << std::right << std::fixed << std::setprecision(3)
              << std::setw(9) << t.milliseconds << " ms\n";
    total += t.milliseconds;
  }
  std::cout << "  " << std::left << std::setw(18) << "total" << std::right << std::setw(9) << total << " ms\n";
  std::cout.unsetf(std::ios::floatfield);
}

} // namespace

glm::uvec2 parseSize(const std::string& text) {
  // Decimal digits, 'x', decimal digits: nothing else, not even a space or a sign.
  const std::size_t x = text.find('x');
  const auto digits = [&](std::size_t from, std::size_t to) {
    return to > from && to - from <= 6 && text.find_first_not_of("0123456789", from) >= to;
  };
  if (x == std::string::npos || !digits(0, x) || !digits(x + 1, text.size()))
    throw std::invalid_argument("--size: expected WIDTHxHEIGHT such as 1280x720, got \"" + text + "\"");
  const auto w = static_cast<unsigned>(std::stoul(text.substr(0, x)));
  const auto h = static_cast<unsigned>(std::stoul(text.substr(x + 1)));
  if (w < 16 || h < 16 || w > 16384 || h > 16384)
    throw std::invalid_argument("--size: each side must be in [16, 16384], got \"" + text + "\"");
  return {w, h};
}

namespace {

// The picture a command draws: the user's choice, else the scene camera's size and the device's
// primitive.
PictureOptions pictureOptions(const PictureChoice& choice, const compute::Scene& scene) {
  PictureOptions options;
  options.size = choice.size.value_or(glm::uvec2(static_cast<unsigned>(scene.render.camera.width),
                                                 static_cast<unsigned>(scene.render.camera.height)));
  options.primitive = choice.primitive;
  options.lodStrands = choice.lodStrands;
  return options;
}

} // namespace

int renderViews(const compute::Scene& scene, const std::string& sourceName, const std::vector<RenderView>& views,
                const PictureChoice& picture, const DeviceOptions& device) {
  compute::PreparedScene prepared = compute::prepareScene(scene, sourceName);
  engine::Context context = makeContext(device);
  printSummary(context, prepared);
  return renderViews(context, prepared, scene, views, picture, device.maxBindingBytes());
}

int renderViews(const engine::Context& context, compute::PreparedScene& prepared, const compute::Scene& scene,
                const std::vector<RenderView>& views, const PictureChoice& picture, std::uint64_t maxBindingBytes) {
  const PictureOptions options = pictureOptions(picture, scene);
  const glm::uvec2 pictureSize = options.size;
  RenderedFrame frame(context, prepared, scene, options, false, maxBindingBytes);
  frame.setPassTimes(picture.passTimes);
  printBatches(frame);
  // The hairstyle is formed once: by the measuring, or for the first view; every view after draws it.
  bool formed = false;
  if (options.lodStrands && !views.empty()) {
    measureCompensationFor(frame, prepared, scene, views.front().camera);
    formed = true;
  }
  for (const RenderView& view : views) {
    const auto times = formed ? frame.redraw(view.camera, styleOf(scene)) : frame.run(view.camera, styleOf(scene));
    formed = true;
    writePng(view.out, frame.readPixels(), pictureSize.x, pictureSize.y);
    std::cout << "picture: " << view.out.string() << " (" << pictureSize.x << "x" << pictureSize.y << ", "
              << pictureDescription(*frame.renderer()) << ", " << withThousands(frame.renderer()->drawnStrands())
              << " strands drawn)\n";
    printPassTimes(times);
  }
  return 0;
}

int runRender(const RenderOptions& options, const DeviceOptions& device) {
  const compute::Scene scene = compute::loadScene(options.scene);
  return renderViews(scene, options.scene.string(), std::vector<RenderView>{{scene.render.camera, options.out}},
                     options.picture, device);
}

int runExport(const ExportOptions& options, const DeviceOptions& device) {
  if (options.format != "hair" && options.format != "usd")
    throw std::invalid_argument("--format: expected \"hair\" (cyHair) or \"usd\" (USD text), got \"" + options.format + "\"");
  if (options.points != "render" && options.points != "control")
    throw std::invalid_argument("--points: expected \"render\" or \"control\", got \"" + options.points + "\"");
  if (options.frames) return runUsdAnimationExport(options, device);
  const compute::Scene scene = compute::loadScene(options.scene);
  const bool animate = options.frame.has_value();
  engine::Context context = makeContext(device);
  compute::PreparedScene prepared = animate ? prepareForAnimation(scene, options.scene.string())
                                            : compute::prepareScene(scene, options.scene.string());
  printSummary(context, prepared);
  RenderedFrame frame(context, prepared, scene, std::nullopt, animate, device.maxBindingBytes());
  frame.setPassTimes(options.passTimes);
  printBatches(frame);
  std::vector<engine::PassTime> times;
  if (!animate) {
    times = frame.run(scene.render.camera, styleOf(scene));
  } else {
    for (std::uint32_t f = 0; f <= *options.frame; ++f) {
      stopIfInterrupted("at frame " + std::to_string(f) + " of " + std::to_string(*options.frame) + "; " +
                        options.out.string() + " was not written");
      times = frame.runAnimationFrame(f, scene.render.camera, styleOf(scene));
      printProgress(f + 1, *options.frame + 1);
    }
    endProgress();
    std::cout << "frame: " << *options.frame << " (" << std::fixed << std::setprecision(3)
              << static_cast<float>(*options.frame) * frame.frameSeconds() << " s)\n";
    std::cout.unsetf(std::ios::floatfield);
  }
  const compute::StrandSet strands = options.points == "control" ? frame.readControlPoints() : frame.readStrands();
  const std::string info = "hairsketch export of " + options.scene.filename().string();
  if (options.format == "usd")
    compute::writeUsda(std::span<const compute::StrandSet>(&strands, 1), options.out,
                       {scene.physics.frameRate, 1.0, info});
  else
    compute::writeCyHair(strands, options.out, info);
  std::cout << "strands: " << options.out.string() << " (" << (options.format == "usd" ? "USD" : "cyHair") << ", "
            << options.points << " points, " << withThousands(strands.pointCounts.size()) << " strands, "
            << withThousands(strands.points.size()) << " points)\n";
  printPassTimes(times);
  return 0;
}

int runPlay(const PlayOptions& options, const DeviceOptions& device) {
  if (options.frames && (*options.frames < 1 || *options.frames > 100000))
    throw std::invalid_argument("--frames: expected an integer in [1, 100000], got " + std::to_string(*options.frames));
  if (options.video && !findFfmpeg())
    throw std::runtime_error("--video: ffmpeg is not installed (Debian: apt-get install ffmpeg); the PNG frames "
                             "can be written without --video");
  const compute::Scene scene = compute::loadScene(options.scene);
  return playScene(scene, options.scene.string(), options, device);
}

compute::PreparedScene prepareForAnimation(const compute::Scene& scene, const std::string& sourceName) {
  compute::PreparedScene prepared = compute::prepareScene(scene, sourceName);
  if (scene.physics.fullStrands && !prepared.keyFrames) std::cout << "full-strand mode: every strand is simulated\n";
  return prepared;
}

int playScene(const compute::Scene& scene, const std::string& sourceName, const PlayOptions& options,
              const DeviceOptions& device) {
  engine::Context context = makeContext(device);
  compute::PreparedScene prepared = prepareForAnimation(scene, sourceName);
  printSummary(context, prepared);
  return playScene(context, prepared, scene, options, device.maxBindingBytes());
}

int playScene(const engine::Context& context, compute::PreparedScene& prepared, const compute::Scene& scene,
              const PlayOptions& options, std::uint64_t maxBindingBytes) {
  PictureOptions picture = pictureOptions(options.picture, scene);
  picture.showField = options.showField;
  const glm::uvec2 pictureSize = picture.size;
  std::error_code error;
  std::filesystem::create_directories(options.outDir, error);
  if (error) throw std::runtime_error(options.outDir.string() + ": cannot create folder: " + error.message());

  RenderedFrame frame(context, prepared, scene, picture, true, maxBindingBytes);
  frame.setPassTimes(options.picture.passTimes);
  printBatches(frame);
  if (picture.lodStrands) // measured on the hairstyle at rest, before the first frame moves it
    frame.renderer()->setCompensation(
        announced(measureCompensationAtRest(context, prepared, scene, picture, scene.render.camera, maxBindingBytes)));
  std::cout << "pictures: " << pictureSize.x << "x" << pictureSize.y << ", " << pictureDescription(*frame.renderer())
            << "\n";
  if (const compute::KeyFrameTimeline* keys = frame.frame().timeline()) {
    const compute::KeyFrameTimeline& timeline = *keys;
    std::cout << "key frames: " << timeline.keyCount() << " keys, " << timeline.trackCount() << " tracks, "
              << timeline.frameCount() << " frames at " << scene.physics.frameRate << " fps";
    if (frame.frame().hybrid())
      std::cout << "; hybrid with physics (weight " << scene.keyFrames.physicsWeight << ", "
                << prepared.forceSegments.size() << " force segments)";
    std::cout << "\n";
  } else {
    std::cout << "physics: " << scene.physics.subSteps << " sub-steps a frame at " << scene.physics.frameRate
              << " fps, " << prepared.forceSegments.size() << " force segments from " << scene.forceStrokes.size()
              << " strokes\n";
  }
  const std::uint32_t frames = options.frames.value_or(
      prepared.keyFrames ? static_cast<std::uint32_t>(std::min<std::uint64_t>(prepared.keyFrames->frameCount(), 100000))
                         : 120u);
  std::map<std::string, std::vector<double>> samples;
  std::vector<std::string> order;
  for (std::uint32_t f = 0; f < frames; ++f) {
    char name[32];
    if (f > 0) std::snprintf(name, sizeof(name), "frame-%05u.png", f - 1);
    stopIfInterrupted(f == 0 ? "before the first frame; nothing was written"
                             : "after " + std::to_string(f) + " of " + std::to_string(frames) +
                                   " frames: frame-00000.png to " + name + " in " + options.outDir.string() +
                                   " are whole, nothing later was written" + (options.video ? ", no video" : ""));
    const auto times = frame.runAnimationFrame(f, scene.render.camera, styleOf(scene));
    for (const auto& t : times) {
      if (!samples.count(t.name)) order.push_back(t.name);
      samples[t.name].push_back(t.milliseconds);
    }
    std::snprintf(name, sizeof(name), "frame-%05u.png", f);
    writePng(options.outDir / name, frame.readPixels(), pictureSize.x, pictureSize.y);
    printProgress(f + 1, frames);
  }
  endProgress();
  std::cout << "frames: " << frames << " in " << options.outDir.string() << " (frame-00000.png ...)\n";
  std::vector<engine::PassTime> medians;
  for (const auto& name : order) {
    auto v = samples[name];
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    medians.push_back({name, v[v.size() / 2]});
  }
  std::cout << "median over frames, ";
  printPassTimes(medians);
  if (options.video) {
    const auto ffmpeg = findFfmpeg();
    if (!ffmpeg) throw std::runtime_error("--video: ffmpeg is not installed (Debian: apt-get install ffmpeg)");
    encodeVideo(*ffmpeg, options.outDir, scene.physics.frameRate, *options.video);
    std::cout << "video: " << options.video->string() << "\n";
  }
  return 0;
}

int runInfo(const InfoOptions& options) {
  const compute::Scene scene = compute::loadScene(options.scene);
  const compute::PreparedScene prepared = compute::prepareScene(scene, options.scene.string());
  const auto& layout = prepared.layout;
  std::uint32_t minPoints = UINT32_MAX;
  const std::uint32_t maxPoints = layout.longestSkeleton();
  std::size_t loops = 0;
  for (const auto& w : layout.wisps) minPoints = std::min(minPoints, w.controlPointCount);
  for (const auto& w : prepared.wisps) loops += w.loopCount;
  std::size_t strokes = 0;
  for (const auto& w : scene.wisps) strokes += w.stroke ? 1 : 0;
  const double meanPoints = static_cast<double>(layout.strandPointCount) / layout.strandCount();
  const double meanRender = static_cast<double>(layout.renderPointCount) / layout.strandCount();

  nlohmann::ordered_json j;
  j["scene"] = options.scene.string();
  j["version"] = scene.version;
  j["head"] = prepared.head->description();
  j["wisps"] = layout.wispCount();
  j["wispsFromStrokes"] = strokes;
  j["loops"] = loops;
  j["strands"] = layout.strandCount();
  j["controlPointsPerStrand"] = {{"min", minPoints}, {"mean", meanPoints}, {"max", maxPoints}};
  j["renderPointsPerStrand"] = {{"mean", meanRender}, {"max", layout.maxRenderPointsPerStrand}};
  j["controlPoints"] = layout.strandPointCount;
  j["renderPoints"] = layout.renderPointCount;
  j["samplesPerSegment"] = scene.render.samplesPerSegment;
  j["keyFrames"] = nlohmann::json::array();
  std::string keyFrameText = "none\n";
  if (prepared.keyFrames) {
    const compute::KeyFrameTimeline& timeline = *prepared.keyFrames;
    const auto keyWisps = compute::resolveKeyFrames(scene, options.scene.string());
    std::ostringstream text;
    text << timeline.keyCount() << " keys over " << timeline.frameCount() << " frames ("
         << std::fixed << std::setprecision(2)
         << static_cast<double>(timeline.frameCount() - 1) / scene.physics.frameRate << " s), " << std::defaultfloat
         << timeline.trackCount() << " tracks, drag noise " << scene.keyFrames.dragNoise << ", "
         << (scene.keyFrames.physicsWeight > 0.0f ? "hybrid with physics, weight " + std::to_string(scene.keyFrames.physicsWeight)
                                                  : std::string("pure key frames"))
         << "\n";
    for (std::uint32_t k = 0; k < timeline.keyCount(); ++k) {
      std::uint64_t strands = 0;
      for (const auto& w : keyWisps[k]) strands += w.strandCount;
      nlohmann::ordered_json key{{"key", k}, {"frame", timeline.keyStarts[k]}, {"wisps", keyWisps[k].size()},
                                 {"strands", strands}};
      text << "  key " << k << " at frame " << timeline.keyStarts[k] << ": " << keyWisps[k].size() << " wisps, "
           << withThousands(strands) << " strands";
      if (k > 0) {
        const compute::KeyFrameDesc& d = scene.keyFrames.keys[k - 1];
        key["inbetweens"] = d.inbetweens;
        if (d.wisps) {
          key["change"] = "hairstyle";
          text << " (a new hairstyle)";
        } else {
          key["change"] = {{"replaced", d.replace.size()}, {"removed", d.remove.size()}, {"added", d.add.size()}};
          text << " (" << d.replace.size() << " re-sketched, " << d.remove.size() << " removed, " << d.add.size()
               << " added)";
        }
      }
      text << "\n";
      j["keyFrames"].push_back(std::move(key));
    }
    j["keyFrameTimeline"] = {{"frames", timeline.frameCount()}, {"tracks", timeline.trackCount()},
                             {"dragNoise", scene.keyFrames.dragNoise}, {"seed", scene.keyFrames.seed},
                             {"physicsWeight", scene.keyFrames.physicsWeight}};
    keyFrameText = text.str();
  }
  const compute::PhysicsDesc& p = scene.physics;
  j["physics"] = {{"enabled", p.enabled},           {"frameRate", p.frameRate},
                  {"subSteps", p.subSteps},         {"lengthIterations", p.lengthIterations},
                  {"gravity", {p.gravity.x, p.gravity.y, p.gravity.z}},
                  {"damping", p.damping},           {"rootStiffness", p.rootStiffness},
                  {"bendStiffness", p.bendStiffness}, {"shapeStiffness", p.shapeStiffness},
                  {"collisionMargin", p.collisionMargin}, {"friction", p.friction},
                  {"fieldResolution", p.fieldResolution}, {"fieldFalloffCells", p.fieldFalloffCells},
                  {"distanceResolution", p.distanceResolution}, {"fullStrands", p.fullStrands}};
  j["forceStrokes"] = nlohmann::json::array();
  for (const auto& f : scene.forceStrokes)
    j["forceStrokes"].push_back({{"samples", f.stroke.samples.size()}, {"strength", f.strength},
                                 {"startTime", f.startTime}, {"duration", f.duration}});
  if (options.json) {
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << "scene: " << options.scene.string() << " (version " << scene.version << ")\n"
            << "head: " << prepared.head->description() << "\n"
            << "wisps: " << layout.wispCount() << " (" << strokes << " from raw strokes, " << loops
            << " loops made into curls)\n"
            << "strands: " << withThousands(layout.strandCount()) << "\n"
            << "control points per strand: " << minPoints << " to " << maxPoints << " (mean " << std::fixed
            << std::setprecision(1) << meanPoints << ")\n"
            << "render points per strand: mean " << meanRender << ", max " << layout.maxRenderPointsPerStrand
            << " (" << scene.render.samplesPerSegment << " per segment)\n"
            << "render points: " << withThousands(layout.renderPointCount) << "\n"
            << "key frames: " << keyFrameText
            << "physics: " << (p.enabled ? "on" : "off") << ", " << p.frameRate << " fps, " << p.subSteps
            << " sub-steps, gravity (" << p.gravity.x << ", " << p.gravity.y << ", " << p.gravity.z << "), bend "
            << p.bendStiffness << ", root " << p.rootStiffness << ", shape " << p.shapeStiffness << "\n"
            << "force strokes: " << scene.forceStrokes.size() << "\n";
  return 0;
}

} // namespace hs::app
