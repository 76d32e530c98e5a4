// The subcommands of the hairsketch program, each a function from parsed options to an exit code.
// They print the device, the strand and point counts and the GPU time of each pass.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include <vector>

#include <glm/glm.hpp>

#include "Camera.h"
#include "DeviceChoice.h"
#include "HairRenderer.h"

namespace hs::compute {
struct PreparedScene;
struct Scene;
} // namespace hs::compute

namespace hs::engine {
class Context;
}

namespace hs::app {

// What every command that draws pictures lets the user choose (none: the scene's or device's).
struct PictureChoice {
  std::optional<glm::uvec2> size;
  std::optional<StrandPrimitive> primitive;
  std::optional<std::uint64_t> lodStrands; // `--lod N`: draw N strands of the hairstyle; none: all
  bool passTimes = false; // `--pass-times`: a timestamp after every pass, each pass's GPU time printed
};

struct RenderOptions {
  std::filesystem::path scene;
  std::filesystem::path out;
  PictureChoice picture;
};

struct ExportOptions {
  std::filesystem::path scene;
  std::filesystem::path out;
  std::string format = "hair";          // "hair" (cyHair) or "usd" (USD text, .usda)
  bool passTimes = false;               // `--pass-times`, as PictureChoice's
  std::optional<std::uint32_t> frame; // animation frame to export (simulated from rest); none: at rest
  std::optional<std::uint32_t> frames; // USD only: frames 0 .. frames-1 as time samples
  std::string points = "render";       // "render" (spline-expanded) or "control" (every strand's control points)
};

struct PlayOptions {
  std::filesystem::path scene;
  std::filesystem::path outDir;
  std::optional<std::uint32_t> frames; // none: the whole key-frame timeline, else 120
  PictureChoice picture;
  std::optional<std::filesystem::path> video; // MP4 through ffmpeg
  bool showField = false; // draw the GSFS force field as arrows over every frame
};

struct DemoOptions {
  std::filesystem::path outDir = "hairsketch-demo";
  std::optional<std::filesystem::path> sceneOut;
  PictureChoice picture;
  std::uint32_t frames = 48; // animation frames written to OUT/animation (0: stills only)
  // Frames of the key-frame animation written to OUT/keyframes; none: the whole timeline, 0: skip.
  std::optional<std::uint32_t> keyFrameFrames;
};

struct InfoOptions {
  std::filesystem::path scene;
  bool json = false;
};

struct RenderView {
  compute::Camera camera;
  std::filesystem::path out;
};

// Prepares the scene once and renders it from each view to its PNG file.
int renderViews(const compute::Scene& scene, const std::string& sourceName, const std::vector<RenderView>& views,
                const PictureChoice& picture, const DeviceOptions& device);

int renderViews(const engine::Context& context, compute::PreparedScene& prepared, const compute::Scene& scene,
                const std::vector<RenderView>& views, const PictureChoice& picture,
                std::uint64_t maxBindingBytes = 0);

int runRender(const RenderOptions& options, const DeviceOptions& device);
int runExport(const ExportOptions& options, const DeviceOptions& device);
int runPlay(const PlayOptions& options, const DeviceOptions& device);
// Simulates and renders `options.frames` frames of a scene to numbered PNG files.
int playScene(const compute::Scene& scene, const std::string& sourceName, const PlayOptions& options,
              const DeviceOptions& device);
int playScene(const engine::Context& context, compute::PreparedScene& prepared, const compute::Scene& scene,
              const PlayOptions& options, std::uint64_t maxBindingBytes = 0);

// prepareScene, saying so in full-strand mode (physics.fullStrands: the frame simulates one wisp
// per strand, batch by batch).
compute::PreparedScene prepareForAnimation(const compute::Scene& scene, const std::string& sourceName);
void printSummary(const engine::Context& context, const compute::PreparedScene& prepared);

int runDemo(const DemoOptions& options, const DeviceOptions& device);
int runInfo(const InfoOptions& options);

// "1280x720" -> (1280, 720); throws std::invalid_argument naming the text for anything else or a
// side outside [16, 16384].
glm::uvec2 parseSize(const std::string& text);

} // namespace hs::app
