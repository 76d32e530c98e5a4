#include "Soak.h"

#include <unistd.h>

#include <cstddef>

#if defined(__SANITIZE_ADDRESS__)
#define HS_ADDRESS_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define HS_ADDRESS_SANITIZER 1
#endif
#endif
#ifdef HS_ADDRESS_SANITIZER
// The sanitizer runtime's allocator interface (declared here: GCC installs no allocator_interface.h).
extern "C" std::size_t __sanitizer_get_current_allocated_bytes();
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "Barriers.h"
#include "BenchMeasure.h"
#include "Buffer.h"
#include "Context.h"
#include "DemoScene.h"
#include "DeviceChoice.h"
#include "Frame.h"
#include "HeadDistanceBuffers.h"
#include "HeadDistanceField.h"
#include "PreparedScene.h"
#include "RenderedFrame.h"
#include "Simulation.h"
#include "WispFormation.h"

namespace hs::app {

namespace {

constexpr float kG = 9.81f; // m/s^2; the demo's scene units are metres

// The memory this process holds, in bytes: its resident set (Linux /proc/self/statm). Under
// AddressSanitizer, whose quarantine keeps freed blocks resident (up to 256 MiB by default), the
// heap's live bytes instead: every malloc of the process, the driver's included, goes through it.
#ifdef HS_ADDRESS_SANITIZER
constexpr const char* kMemoryMeasure = "live heap";
std::uint64_t memoryBytes() { return __sanitizer_get_current_allocated_bytes(); }
#else
constexpr const char* kMemoryMeasure = "resident memory";
std::uint64_t memoryBytes() {
  std::ifstream statm("/proc/self/statm");
  std::uint64_t size = 0, resident = 0;
  statm >> size >> resident;
  return resident * static_cast<std::uint64_t>(sysconf(_SC_PAGESIZE));
}
#endif

// A stroke drawn straight across the head on the scene camera's screen at `angle`, through a point
// `offset` (in head radii on screen) from the head's centre.
compute::Stroke strokeAcross(const compute::Scene& scene, glm::vec3 center, float radius, float angle, glm::vec2 offset) {
  const compute::Camera& camera = scene.render.camera;
  const glm::vec2 middle = camera.project(center);
  const float pixels = glm::distance(middle, camera.project(center + glm::vec3(radius, 0.0f, 0.0f)));
  const glm::vec2 along(std::cos(angle), std::sin(angle));
  compute::Stroke stroke;
  stroke.camera = camera;
  for (int i = 0; i <= 8; ++i) {
    compute::StrokeSample sample;
    sample.screen = middle + pixels * (offset + (static_cast<float>(i) / 4.0f - 1.0f) * 1.5f * along);
    sample.time = 0.02 * i;
    stroke.samples.push_back(sample);
  }
  return stroke;
}

// Over `seconds`: a gust every 1.5 s on average (random direction and place, up to maxG g, 0.1 to
// 0.6 s long) and a wind that turns every 4 s (a stroke 4 s long at 20 to 200 m/s^2, in a new
// direction each time), all acting through the whole depth of the grid.
std::vector<compute::ForceStrokeDesc> soakForces(const compute::Scene& scene, glm::vec3 center, float radius,
                                                 double seconds, std::uint32_t seed, float maxG) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  std::vector<compute::ForceStrokeDesc> forces;
  const auto add = [&](float start, float duration, float strength) {
    compute::ForceStrokeDesc f;
    f.stroke = strokeAcross(scene, center, radius, 6.2831853f * unit(random), {unit(random) - 0.5f, unit(random) - 0.5f});
    f.startTime = start;
    f.duration = duration;
    f.strength = strength;
    f.depth = compute::ForceStrokeDesc::Depth::Through;
    forces.push_back(f);
  };
  for (double t = 0.0; t < seconds; t += 4.0) add(static_cast<float>(t), 4.0f, 20.0f + 180.0f * unit(random));
  for (double t = 0.2; t < seconds; t += 3.0 * unit(random)) add(static_cast<float>(t), 0.1f + 0.5f * unit(random), maxG * kG * unit(random));
  return forces;
}

struct Figures {
  std::uint64_t nonFinite = 0;
  double massStretch = 0.0;   // percent, the largest seen
  double strandStretch = 0.0; // percent
  double closest = std::numeric_limits<double>::infinity();
  std::string closestWhere; // the frame, strand and render point of the closest
  std::uint64_t rootsMoved = 0;
  std::uint64_t memoryAfterWarmup = 0;
  std::uint64_t memoryAtEnd = 0;
  std::uint32_t checks = 0;
};

template <typename T>
std::uint64_t nonFiniteIn(const std::vector<T>& values) {
  const auto* f = reinterpret_cast<const float*>(values.data());
  std::uint64_t n = 0;
  for (std::size_t i = 0; i < values.size() * sizeof(T) / sizeof(float); ++i) n += std::isfinite(f[i]) ? 0u : 1u;
  return n;
}

// Every batch's strand roots (each strand's first render point), from its render points.
void addRoots(const compute::Frame::Batch& batch, const std::vector<glm::vec4>& points, std::vector<glm::vec4>& roots) {
  for (const gpu::StrandGpu& s : batch.scene->layout.strands) roots.push_back(points[s.firstRenderPoint]);
}

// One check: every batch's render points, strand points and masses read back once.
void check(const engine::Context& context, const compute::Frame& frame, const compute::HeadDistanceField& field,
           std::vector<glm::vec4>& roots, std::uint64_t frameNumber, Figures& figures) {
  const bool firstCheck = roots.empty();
  std::size_t root = 0;
  for (const compute::Frame::Batch& b : frame.batches()) {
    const compute::HairBuffers& hair = b.formation->buffers();
    const auto points = hair.readRenderPoints(context);
    figures.nonFinite += nonFiniteIn(points) + nonFiniteIn(engine::readBufferAs<glm::vec4>(context, hair.strandPoints)) +
                         nonFiniteIn(engine::readBufferAs<gpu::MassGpu>(context, b.simulation->buffers().masses));
    if (firstCheck) addRoots(b, points, roots); // placed by frame 0
    for (const gpu::StrandGpu& s : b.scene->layout.strands)
      figures.rootsMoved += points[s.firstRenderPoint] == roots[root++] ? 0u : 1u;
    const HeadClearance c = closestToHead(b, points, field);
    if (c.distance < figures.closest) {
      figures.closest = c.distance;
      char where[160];
      std::snprintf(where, sizeof(where), "frame %llu, wisp %u, strand %u (imitator %u), render point %u at (%.4f, %.4f, %.4f)",
                    static_cast<unsigned long long>(frameNumber), c.wisp, c.strand, c.imitator, c.point, c.position.x,
                    c.position.y, c.position.z);
      figures.closestWhere = where;
    }
  }
  figures.massStretch = std::max(figures.massStretch, stretchPercent(context, frame));
  figures.strandStretch = std::max(figures.strandStretch, strandStretchPercent(context, frame).value_or(0.0));
  ++figures.checks;
}

bool soakMode(const engine::Context& context, const SoakOptions& options, bool fullStrands) {
  compute::Scene scene = compute::makeDemoScene();
  scene.physics.fullStrands = fullStrands;
  if (fullStrands && options.fullStrands > 0) {
    std::uint64_t total = 0;
    for (const compute::WispDesc& w : scene.wisps) total += w.strandCount;
    const double scale = static_cast<double>(options.fullStrands) / static_cast<double>(total);
    for (compute::WispDesc& w : scene.wisps)
      w.strandCount = std::max<std::uint32_t>(1, static_cast<std::uint32_t>(std::lround(w.strandCount * scale)));
  }
  scene.physics.subSteps = options.subStepsPerFrame;
  const std::uint64_t frames = (options.subSteps + options.subStepsPerFrame - 1) / options.subStepsPerFrame;
  const double seconds = static_cast<double>(frames) / scene.physics.frameRate;
  const std::unique_ptr<compute::Head> head = compute::loadHead(scene.head);
  scene.forceStrokes = soakForces(scene, head->skull().center, head->skull().radius, seconds, options.seed, options.maxGustG);
  compute::PreparedScene prepared = compute::prepareScene(scene, "soak");
  const compute::HeadDistanceBuffers headBuffers(context, *prepared.distance);
  const float margin = RenderedFrame::renderCollisionMargin(prepared);
  const compute::Frame frame(context, prepared, scene, compute::Frame::Motion::Physics, headBuffers, margin);
  std::printf("soak, %s: %llu sub-steps (%llu frames of %u, %.0f s simulated), %zu force strokes, %llu strands, "
              "%llu masses, %zu batch%s\n",
              fullStrands ? "every strand simulated" : "skeletons simulated",
              static_cast<unsigned long long>(frames * options.subStepsPerFrame), static_cast<unsigned long long>(frames),
              options.subStepsPerFrame, seconds, scene.forceStrokes.size(),
              static_cast<unsigned long long>(frame.strandCount()), static_cast<unsigned long long>(frame.massCount()),
              frame.batches().size(), frame.batches().size() == 1 ? "" : "es");

  const auto start = std::chrono::steady_clock::now();
  const bool terminal = isatty(STDOUT_FILENO) != 0;
  Figures figures;
  std::vector<glm::vec4> roots;
  std::uint64_t done = 0;
  int shownTenth = 0;
  while (done < frames) {
    const std::uint64_t chunk = std::min<std::uint64_t>(done == 0 ? 1 : options.checkEvery, frames - done);
    context.submitAndWait([&](VkCommandBuffer cmd) {
      for (std::uint64_t i = 0; i < chunk; ++i, ++done) {
        if (done > 0) engine::computeToCompute(cmd); // the previous frame's render points
        frame.record(cmd, nullptr, done);
      }
    });
    check(context, frame, *prepared.distance, roots, done - 1, figures);
    if (figures.checks == 3) figures.memoryAfterWarmup = memoryBytes();
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const int tenth = static_cast<int>(10 * done / frames);
    if (terminal) {
      std::printf("\r  %llu of %llu frames, %.0f s", static_cast<unsigned long long>(done),
                  static_cast<unsigned long long>(frames), elapsed);
      std::fflush(stdout);
    } else if (tenth > shownTenth) {
      shownTenth = tenth;
      std::printf("  %d %% (%.0f s)\n", 10 * tenth, elapsed);
      std::fflush(stdout);
    }
  }
  figures.memoryAtEnd = memoryBytes();
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (terminal) std::printf("\n");

  const double growthMiB = figures.memoryAfterWarmup == 0
                               ? 0.0
                               : (static_cast<double>(figures.memoryAtEnd) - static_cast<double>(figures.memoryAfterWarmup)) /
                                     (1024.0 * 1024.0);
  const double floor = margin - 1e-4;
  const bool ok = figures.nonFinite == 0 && figures.massStretch <= 1.0 && figures.strandStretch <= 1.0 &&
                  figures.closest >= floor && figures.rootsMoved == 0 && growthMiB < 1.0;
  std::printf("  %u checks in %.0f s: non-finite values %llu; largest stretch of a mass segment %.4f %%, of a formed "
              "strand %.4f %% (at most 1 %%); closest render point %.3f mm from the head (at least %.3f mm); roots "
              "moved %llu; %s %.1f MiB after warm-up, %+.2f MiB at the end (under 1 MiB): %s\n",
              figures.checks, elapsed, static_cast<unsigned long long>(figures.nonFinite), figures.massStretch,
              figures.strandStretch, 1e3 * figures.closest, 1e3 * floor, static_cast<unsigned long long>(figures.rootsMoved),
              kMemoryMeasure, static_cast<double>(figures.memoryAfterWarmup) / (1024.0 * 1024.0), growthMiB, ok ? "held" : "VIOLATED");
  std::printf("  closest render point: %s\n", figures.closestWhere.c_str());
  return ok;
}

} // namespace

int runSoak(const SoakOptions& options, const DeviceOptions& device) {
  if (options.modes != "skeleton" && options.modes != "full" && options.modes != "both")
    throw std::invalid_argument("--modes: expected skeleton, full or both, got \"" + options.modes + "\"");
  if (options.subSteps < 1 || options.subSteps > 100000000)
    throw std::invalid_argument("--sub-steps: expected an integer in [1, 100000000], got " + std::to_string(options.subSteps));
  if (options.subStepsPerFrame < 1 || options.subStepsPerFrame > 64)
    throw std::invalid_argument("--sub-steps-per-frame: expected an integer in [1, 64], got " +
                                std::to_string(options.subStepsPerFrame));
  if (options.checkEvery < 1) throw std::invalid_argument("--check-every: expected at least 1, got 0");
  engine::Context context = makeContext(device);
  std::printf("device: %s\n", context.deviceName().c_str());
  bool ok = true;
  if (options.modes != "full") ok = soakMode(context, options, false) && ok;
  if (options.modes != "skeleton") ok = soakMode(context, options, true) && ok;
  return ok ? 0 : 1;
}

} // namespace hs::app
