#include "Bench.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <stdexcept>
#include <thread>

#include <unistd.h>

#include "BandwidthPass.h"
#include "BenchCpuFrame.h"
#include "BenchReport.h"
#include "DeviceChoice.h"
#include "ComputePass.h"
#include "Context.h"
#include "DemoScene.h"
#include "GpuTimer.h"
#include "HairBatches.h"
#include "HeadDistanceBuffers.h"
#include "OfflineFrame.h"
#include "PreparedScene.h"
#include "Simulation.h"
#include "SyntheticScene.h"
#include "WispFormation.h"
#include "hair_shared.h"
#include "keyframe_shared.h"

namespace hs::app {

namespace {

struct BenchConfig {
  std::string name;
  std::string group;
  compute::SyntheticSpec spec;
  bool fullStrands = false;
  bool render = false;            // the whole frame drawn at 1280x720 (OfflineFrame)
  std::optional<double> paperFps; // Table 1 of the paper
  std::string target;
  bool keyFrames = false;         // the hairstyle swings right, then left, over three key frames
  float physicsWeight = 0.0f;     // > 0: the physics-key-frame hybrid
};

constexpr std::uint32_t kRenderWidth = 1280, kRenderHeight = 720;
constexpr std::uint32_t kSweepPoints = 32;
// Strands per wisp in the sweeps, as in the demo (15,449 strands over 150 wisps): past that the
// Archimedes spiral carries imitators far from their skeleton and into the head, and the rows would
// measure a hairstyle nobody sketches.
constexpr std::uint64_t kSweepStrandsPerWisp = 100;

std::uint32_t sweepWisps(std::uint64_t strands) {
  return static_cast<std::uint32_t>(
      std::max<std::uint64_t>(std::min<std::uint64_t>(150, strands), strands / kSweepStrandsPerWisp));
}

std::string countName(std::uint64_t n) {
  if (n >= 1000000 && n % 1000000 == 0) return std::to_string(n / 1000000) + "M";
  if (n >= 1000 && n % 1000 == 0) return std::to_string(n / 1000) + "k";
  return std::to_string(n);
}

// The paper's Table 1: wisps, strands and the frame rate it measured.
struct Table1 {
  std::uint32_t wisps;
  std::uint64_t strands;
  double fps;
};
constexpr Table1 kTable1[] = {{50, 1250, 36.0}, {50, 5000, 24.0}, {100, 2000, 25.0}};

// Key frames (§4.2): each Table 1 configuration played over three keys (KeyFramePlayer), pure and
// as the hybrid with physics.
std::vector<BenchConfig> keyFrameConfigs(const BenchOptions& options) {
  std::vector<BenchConfig> out;
  for (const Table1& t : kTable1) {
    const std::string id = std::to_string(t.wisps) + "x" + std::to_string(t.strands);
    for (const float weight : {0.0f, 0.5f}) {
      BenchConfig c{"table1-" + id + (weight > 0.0f ? "-hybrid" : "-keyframes"), "table1", {t.wisps, t.strands, 0},
                    false, false, t.fps, ""};
      c.target = "compute >= 10x paper fps (" + std::to_string(static_cast<int>(10 * t.fps)) + ")";
      c.keyFrames = true;
      c.physicsWeight = weight;
      out.push_back(c);
    }
    if (options.quick) break;
  }
  return out;
}

// Keys 1 and 2 of a key-frame row: every wisp swung 3 cm to the right at its tip, then to the left,
// so the direction reverses at key 1 and slow-in/slow-out works there.
void addSwingKeys(compute::Scene& scene) {
  for (const float side : {1.0f, -1.0f}) {
    compute::KeyFrameDesc key;
    key.inbetweens = 23;
    std::vector<compute::WispDesc> wisps = scene.wisps;
    for (compute::WispDesc& w : wisps)
      for (std::size_t j = 1; j < w.controlPoints.size(); ++j)
        w.controlPoints[j].position.x +=
            side * 0.03f * static_cast<float>(j) / static_cast<float>(w.controlPoints.size() - 1);
    key.wisps = std::move(wisps);
    scene.keyFrames.keys.push_back(std::move(key));
  }
}

std::vector<BenchConfig> configurations(const BenchOptions& options) {
  std::vector<BenchConfig> out;
  for (const Table1& t : kTable1) {
    const std::string id = std::to_string(t.wisps) + "x" + std::to_string(t.strands);
    BenchConfig c{"table1-" + id, "table1", {t.wisps, t.strands, 0}, false, false, t.fps, ""};
    c.target = "compute >= 10x paper fps (" + std::to_string(static_cast<int>(10 * t.fps)) + ")";
    out.push_back(c);
    BenchConfig r{"render-" + id, "render", {t.wisps, t.strands, 0}, false, true, t.fps, ""};
    r.target = "rendered 1280x720 frame >= paper fps (" + std::to_string(static_cast<int>(t.fps)) + ")";
    out.push_back(r);
    if (options.quick) break;
  }
  for (const BenchConfig& k : keyFrameConfigs(options)) out.push_back(k);

  std::vector<std::uint64_t> sweep = options.strands;
  if (sweep.empty())
    sweep = options.quick ? std::vector<std::uint64_t>{1000} : std::vector<std::uint64_t>{1000, 10000, 100000, 1000000};
  for (std::uint64_t n : sweep) {
    BenchConfig c{"strands-" + countName(n), "strands", {sweepWisps(n), n, kSweepPoints}, false, false, {}, ""};
    if (n == 100000) c.target = "compute >= 60 fps";
    out.push_back(c);
  }
  if (!options.quick)
    for (std::uint32_t points : {8u, 16u, 64u})
      out.push_back({"points-" + std::to_string(points), "points", {150, 10000, points}, false, false, {}, ""});

  const std::vector<std::uint64_t> full =
      options.quick ? std::vector<std::uint64_t>{1000} : std::vector<std::uint64_t>{10000, 50000, 100000};
  for (std::uint64_t n : full) {
    BenchConfig c{"full-" + countName(n), "full", {sweepWisps(n), n, kSweepPoints}, true, false, {}, ""};
    if (n == 50000) c.target = "60 Hz with stretch <= 1 %";
    if (n == 100000) c.target = "dynamics <= 8 ns per point per step";
    out.push_back(c);
  }
  if (!options.only.empty())
    std::erase_if(out, [&](const BenchConfig& c) { return c.name.find(options.only) == std::string::npos; });
  return out;
}

BenchStat statOf(std::vector<double> values) {
  BenchStat s;
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  s.median = n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
  s.min = values.front();
  s.max = values.back();
  return s;
}

double medianOf(std::vector<double> values) { return statOf(std::move(values)).median; }

// Per-pass sums over batches, pass order as first recorded.
void accumulate(const std::vector<engine::PassTime>& times, std::vector<std::string>& order,
                std::map<std::string, std::vector<double>>& samples) {
  std::map<std::string, double> frame;
  for (const engine::PassTime& t : times) {
    if (!frame.contains(t.name) && std::find(order.begin(), order.end(), t.name) == order.end()) order.push_back(t.name);
    frame[t.name] += t.milliseconds;
  }
  for (const auto& [name, ms] : frame) samples[name].push_back(ms);
}

// Compulsory bytes of each pass: every element of every buffer the kernel reads or writes, once.
std::map<std::string, std::uint64_t> passBytes(const std::vector<const compute::HairLayout*>& layouts,
                                               const compute::PreparedScene& prepared) {
  std::map<std::string, std::uint64_t> bytes;
  const gpu::GridGpu& g = prepared.forceGrid;
  const std::uint64_t cells = std::uint64_t{g.cellsX} * g.cellsY * g.cellsZ;
  bytes["force field"] = (cells * 16 + prepared.forceSegments.size() * sizeof(gpu::ForceSegmentGpu)) * layouts.size();
  for (const compute::HairLayout* layout : layouts) {
    const compute::HairLayout& l = *layout;
    const std::uint64_t W = l.wispCount(), S = l.strandCount(), CP = l.controlPoints.size();
    const std::uint64_t SP = l.strandPointCount, RP = l.renderPointCount;
    bytes["dynamics"] += CP * (2 * sizeof(gpu::MassGpu) + sizeof(gpu::MassRestGpu)) +
                         W * (sizeof(gpu::FrameGpu) + sizeof(gpu::WispGpu));
    bytes["reconstruct"] += CP * (sizeof(gpu::MassGpu) + sizeof(gpu::MassRestGpu) + 16) +
                            W * (sizeof(gpu::FrameGpu) + sizeof(gpu::WispGpu));
    bytes["skeleton frames"] += CP * (sizeof(gpu::ControlPointGpu) + sizeof(gpu::FrameGpu)) +
                                W * (sizeof(gpu::WispGpu) + sizeof(gpu::StrandRootGpu));
    bytes["imitator offsets"] += S * (sizeof(gpu::StrandGpu) + sizeof(gpu::StrandRootGpu)) +
                                 CP * (sizeof(gpu::ControlPointGpu) + sizeof(gpu::FrameGpu)) + SP * 16;
    std::uint64_t fuzzy = 0;
    for (const gpu::WispGpu& w : l.wisps) {
      bool any = false;
      for (std::uint32_t j = 1; j < w.controlPointCount; ++j)
        any = any || l.controlPoints[w.firstControlPoint + j].fuzziness > 0.0f;
      if (!any) continue;
      for (std::uint32_t s = w.firstStrand + 1; s < w.firstStrand + w.strandCount; ++s) fuzzy += l.strands[s].pointCount;
    }
    bytes["fuzziness"] += S * sizeof(gpu::StrandGpu) + fuzzy * 32;
    bytes["spline expand"] += S * sizeof(gpu::StrandGpu) + SP * 16 + RP * 16;
    bytes["head collision"] += S * sizeof(gpu::StrandGpu) + RP * 32;
    bytes["spiral roots"] += S * (sizeof(gpu::StrandGpu) + sizeof(gpu::StrandRootGpu));
    // Key frames: both keys' nodes read, the skeletons written, each track's transition and wisp.
    bytes["key frames"] += CP * 3 * sizeof(gpu::ControlPointGpu) + W * (sizeof(gpu::KeyTransitionGpu) + sizeof(gpu::WispGpu));
    bytes["key targets"] += CP * (sizeof(gpu::ControlPointGpu) + sizeof(gpu::MassRestGpu)) +
                            W * (sizeof(gpu::WispGpu) + sizeof(gpu::FrameGpu) + sizeof(gpu::MassGpu));
  }
  return bytes;
}

// Largest |segment / rest length - 1| over every simulated segment, in percent.
double stretchPercent(const engine::Context& context, const compute::HairBatches& batches) {
  double worst = 0.0;
  for (const compute::HairBatches::Batch& b : batches.batches()) {
    if (!b.simulation) continue;
    const auto masses = engine::readBufferAs<gpu::MassGpu>(context, b.simulation->buffers().masses);
    const auto& rest = b.simulation->model().rest;
    for (const gpu::WispGpu& w : b.scene.layout.wisps)
      for (std::uint32_t j = 1; j < w.controlPointCount; ++j) {
        const std::uint32_t i = w.firstControlPoint + j;
        const double restLength = rest[i].target.w;
        if (restLength <= 0.0) continue;
        const double length = glm::length(glm::vec3(masses[i].position) - glm::vec3(masses[i - 1].position));
        worst = std::max(worst, std::abs(length / restLength - 1.0));
      }
  }
  return 100.0 * worst;
}

float renderMargin(const compute::PreparedScene& prepared) { return 0.005f * prepared.head->skull().radius; }

std::uint64_t heapBytes(const engine::Context& context) {
  VkPhysicalDeviceMemoryProperties memory{};
  vkGetPhysicalDeviceMemoryProperties(context.physicalDevice(), &memory);
  std::uint64_t largest = 0;
  for (std::uint32_t i = 0; i < memory.memoryHeapCount; ++i)
    if (memory.memoryHeaps[i].flags & VK_MEMORY_HEAP_DEVICE_LOCAL_BIT)
      largest = std::max<std::uint64_t>(largest, memory.memoryHeaps[i].size);
  return largest;
}

// Device bytes a layout will take, before anything is allocated (so a sweep row past the heap is
// reported, not attempted).
std::uint64_t estimateBytes(const compute::HairLayout& l, bool fullStrands) {
  const std::uint64_t S = l.strandCount(), SP = l.strandPointCount, RP = l.renderPointCount, CP = l.controlPoints.size();
  std::uint64_t bytes = RP * 16 + SP * 16 + S * (sizeof(gpu::StrandGpu) + sizeof(gpu::StrandRootGpu)) +
                        CP * (sizeof(gpu::ControlPointGpu) + sizeof(gpu::FrameGpu) + sizeof(gpu::MassGpu) +
                              sizeof(gpu::MassRestGpu));
  if (fullStrands)
    bytes += SP * (sizeof(gpu::ControlPointGpu) + sizeof(gpu::FrameGpu) + sizeof(gpu::MassGpu) +
                   sizeof(gpu::MassRestGpu)) +
             S * (sizeof(gpu::WispGpu) + 2 * sizeof(gpu::FrameGpu));
  return bytes;
}

// A bar on stderr while rows run, when stderr is a terminal; otherwise one line per row.
class Progress {
public:
  explicit Progress(std::size_t rows) : mRows(rows), mTerminal(isatty(fileno(stderr)) != 0) {}
  void show(std::size_t row, const std::string& name, std::uint32_t done, std::uint32_t total) const {
    if (!mTerminal) {
      if (done == 1) std::cerr << "bench: row " << row + 1 << "/" << mRows << " " << name << "\n";
      return;
    }
    constexpr int kWidth = 24;
    const double fraction = (static_cast<double>(row) + (total ? static_cast<double>(done) / total : 0.0)) /
                            static_cast<double>(std::max<std::size_t>(mRows, 1));
    const int filled = static_cast<int>(fraction * kWidth);
    std::cerr << "\r[" << std::string(static_cast<std::size_t>(filled), '#')
              << std::string(static_cast<std::size_t>(kWidth - filled), ' ') << "] row " << row + 1 << "/" << mRows
              << " " << name << " frame " << done << "/" << total << "        " << std::flush;
  }
  void finish() const {
    if (mTerminal) std::cerr << "\r" << std::string(80, ' ') << "\r" << std::flush;
  }

private:
  std::size_t mRows;
  bool mTerminal;
};

struct Sketch {
  compute::Scene base;
  std::vector<compute::CapturedWisp> wisps;
};

class BenchRunner {
public:
  BenchRunner(const engine::Context& context, const BenchOptions& options, BenchRun& run)
      : mContext(context), mOptions(options), mRun(run) {
    mSketch.base = compute::makeDemoScene();
    mSketch.wisps = compute::prepareScene(mSketch.base, "built-in demo").wisps;
  }

  BenchRow measure(const BenchConfig& config, std::size_t index, const Progress& progress) {
    BenchRow row;
    row.name = config.name;
    row.group = config.group;
    row.target = config.target;
    compute::Scene scene = compute::makeSyntheticScene(mSketch.base, mSketch.wisps, config.spec);
    scene.physics.enabled = true;
    scene.physics.fullStrands = config.fullStrands;
    if (mOptions.subSteps) scene.physics.subSteps = *mOptions.subSteps;
    if (mOptions.iterations) scene.physics.lengthIterations = *mOptions.iterations;
    if (mOptions.samplesPerSegment) scene.render.samplesPerSegment = *mOptions.samplesPerSegment;
    if (config.keyFrames) {
      addSwingKeys(scene);
      scene.keyFrames.physicsWeight = config.physicsWeight;
    }
    row.subSteps = scene.physics.subSteps;
    row.iterations = scene.physics.lengthIterations;
    row.fullStrands = config.fullStrands;
    compute::PreparedScene prepared = compute::prepareScene(scene, config.name);
    const compute::HairLayout& layout = prepared.layout;
    row.wisps = layout.wispCount();
    row.strands = layout.strandCount();
    row.strandPoints = layout.strandPointCount;
    row.renderPoints = layout.renderPointCount;
    for (const gpu::StrandGpu& s : layout.strands) row.pointsPerStrand = std::max(row.pointsPerStrand, s.pointCount);

    const std::uint64_t estimate = estimateBytes(layout, config.fullStrands);
    if (estimate > mRun.heapBytes * 9 / 10) {
      row.skipped = "needs about " + std::to_string(estimate >> 20) + " MiB of device memory; the device heap has " +
                    std::to_string(mRun.heapBytes >> 20) + " MiB";
      return row;
    }
    std::uint32_t warmup = mRun.warmup, frames = mRun.frames;
    std::vector<std::string> order;
    std::map<std::string, std::vector<double>> samples;
    std::vector<double> totals;
    auto record = [&](const std::vector<engine::PassTime>& times, std::uint32_t frame) {
      progress.show(index, config.name, frame + 1, warmup + frames + 1);
      double total = 0.0;
      for (const engine::PassTime& t : times) total += t.milliseconds;
      // Rows of seconds a frame (past the paper's scale) keep the sweep within minutes: 1 warm-up
      // frame and 3 measured.
      if (frame == 1 && total > 1000.0) warmup = std::min(warmup, 1u), frames = std::min(frames, 3u);
      if (frame <= warmup) return; // frame 0 places the roots; then the warm-up
      accumulate(times, order, samples);
      totals.push_back(total);
    };

    if (config.keyFrames) {
      // One frame: the key-frame pass (and the hybrid's), every formation pass; no picture.
      OfflineFrame offline(mContext, prepared, scene, std::nullopt, true);
      row.batches = 1;
      row.gpuBytes = offline.formation().buffers().deviceBytes();
      if (config.physicsWeight > 0.0f) row.masses = prepared.layout.controlPoints.size();
      const RenderStyle style = styleOf(scene);
      for (std::uint32_t f = 0; f <= warmup + frames; ++f) record(offline.runAnimationFrame(f, scene.render.camera, style), f);
      fillPasses(row, order, samples, passBytes({&prepared.layout}, prepared));
      if (!mOptions.noCpu) {
        BenchCpuFrame cpu(prepared, scene, renderMargin(prepared), mRun.cpuThreads);
        cpuFrames(row, cpu);
      }
    } else if (config.render) {
      OfflineFrame offline(mContext, prepared, scene, PictureOptions{glm::uvec2(kRenderWidth, kRenderHeight)}, true);
      row.batches = 1;
      const auto& d = offline.simulation()->buffers();
      row.gpuBytes = offline.formation().buffers().deviceBytes() + d.masses.size() + d.rest.size() + d.rootFrames.size();
      row.masses = offline.simulation()->model().masses.size();
      const RenderStyle style = styleOf(scene);
      for (std::uint32_t f = 0; f <= warmup + frames; ++f) record(offline.runAnimationFrame(f, scene.render.camera, style), f);
      fillPasses(row, order, samples, passBytes({&prepared.layout}, prepared));
    } else {
      compute::HeadDistanceBuffers head(mContext, *prepared.distance);
      const float margin = renderMargin(prepared);
      compute::HairBatches batches(mContext, prepared, scene, head, margin, mRun.maxBindingBytes);
      row.batches = static_cast<std::uint32_t>(batches.batches().size());
      row.gpuBytes = batches.deviceBytes() + head.deviceBytes();
      row.masses = batches.massCount();
      engine::GpuTimer timer(mContext, batches.passesPerFrame() + 1);
      for (std::uint32_t f = 0; f <= warmup + frames; ++f) {
        mContext.submitAndWait([&](VkCommandBuffer cmd) {
          timer.begin(cmd);
          batches.recordFrame(cmd, &timer, f);
        });
        record(timer.passTimes(), f);
      }
      row.stretchPercent = stretchPercent(mContext, batches);
      std::vector<const compute::HairLayout*> layouts;
      for (const compute::HairBatches::Batch& b : batches.batches()) layouts.push_back(&b.scene.layout);
      fillPasses(row, order, samples, passBytes(layouts, prepared));
      if (!mOptions.noCpu) cpuBaseline(row, batches, prepared, scene, margin);
    }
    row.frame = statOf(totals);
    for (const BenchPass& p : row.passes)
      if (p.name == "dynamics" && row.masses > 0)
        row.nsPerPointStep = p.gpu.median * 1e6 / (static_cast<double>(row.masses) * row.subSteps);
    judge(row, config);
    return row;
  }

private:
  void fillPasses(BenchRow& row, const std::vector<std::string>& order,
                  const std::map<std::string, std::vector<double>>& samples,
                  const std::map<std::string, std::uint64_t>& bytes) {
    for (const std::string& name : order) {
      BenchPass p;
      p.name = name;
      p.gpu = statOf(samples.at(name));
      if (auto it = bytes.find(name); it != bytes.end()) p.bytes = it->second;
      const double floorMs = static_cast<double>(p.bytes) / (mRun.floorGBps * 1e6);
      p.floorRatio = floorMs > 0.0 ? p.gpu.median / floorMs : 0.0;
      // Dispatch overhead on lavapipe is 0.1-0.2 ms a dispatch; a pass under that says nothing
      // about its kernel.
      if (p.gpu.median < 0.2 * static_cast<double>(row.batches))
        p.limit = "dispatch";
      else if (p.bytes > 0 && p.floorRatio <= 2.0)
        p.limit = "bandwidth";
      else
        p.limit = "compute";
      row.passes.push_back(p);
    }
  }

  void cpuBaseline(BenchRow& row, const compute::HairBatches& batches, const compute::PreparedScene& prepared,
                   const compute::Scene& scene, float margin) {
    BenchCpuFrame cpu(batches, prepared, scene, margin, mRun.cpuThreads);
    cpuFrames(row, cpu);
  }

  void cpuFrames(BenchRow& row, BenchCpuFrame& cpu) {
    std::map<std::string, std::vector<double>> samples;
    std::vector<double> totals;
    for (std::uint32_t f = 1; f <= mRun.cpuFrames; ++f) {
      double total = 0.0;
      for (const engine::PassTime& t : cpu.run(f)) {
        samples[t.name].push_back(t.milliseconds);
        total += t.milliseconds;
      }
      totals.push_back(total);
      if (total > 2000.0) break; // one frame of seconds is figure enough beside the GPU's
    }
    for (BenchPass& p : row.passes)
      if (auto it = samples.find(p.name); it != samples.end()) p.cpuMs = medianOf(it->second);
    row.cpuFrameMs = medianOf(totals);
  }

  static void judge(BenchRow& row, const BenchConfig& config) {
    const double fps = row.frame.median > 0.0 ? 1000.0 / row.frame.median : 0.0;
    if (config.group == "table1" && config.paperFps) row.met = fps >= 10.0 * *config.paperFps;
    if (config.group == "render" && config.paperFps) row.met = fps >= *config.paperFps;
    if (config.name == "strands-100k") row.met = fps >= 60.0;
    if (config.name == "full-50k") row.met = fps >= 60.0 && row.stretchPercent && *row.stretchPercent <= 1.0;
    if (config.name == "full-100k") row.met = row.nsPerPointStep && *row.nsPerPointStep <= 8.0;
  }

  const engine::Context& mContext;
  const BenchOptions& mOptions;
  BenchRun& mRun;
  Sketch mSketch;
};

void measureFloor(const engine::Context& context, BenchRun& run) {
  // Two buffers well past the caches (96 MiB each; quick: 16 MiB, in the last-level cache on
  // many machines, so its figure is an upper bound).
  const std::uint64_t bytes =
      std::min<std::uint64_t>(run.quick ? (16u << 20) : (96u << 20), run.maxStorageBufferRange);
  compute::BandwidthPass copy(context, bytes);
  engine::GpuTimer timer(context, 1);
  std::vector<double> ms;
  const std::uint32_t repeats = run.quick ? 3 : 8;
  for (std::uint32_t i = 0; i <= repeats; ++i) {
    context.submitAndWait([&](VkCommandBuffer cmd) {
      timer.begin(cmd);
      copy.record(cmd);
      timer.mark(cmd, "copy");
    });
    if (i > 0) ms.push_back(timer.passTimes().front().milliseconds);
  }
  run.floorBytes = copy.bytesMoved();
  run.floorMs = statOf(ms);
  run.floorGBps = static_cast<double>(run.floorBytes) / (run.floorMs.median * 1e6);
}

std::string apiVersion(std::uint32_t v) {
  return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v)) + "." +
         std::to_string(VK_API_VERSION_PATCH(v));
}

} // namespace

void validateBenchOptions(const BenchOptions& o) {
  auto range = [](const char* name, std::uint64_t value, std::uint64_t lo, std::uint64_t hi) {
    if (value < lo || value > hi)
      throw std::invalid_argument(std::string(name) + ": expected an integer in [" + std::to_string(lo) + ", " +
                                  std::to_string(hi) + "], got " + std::to_string(value));
  };
  if (o.frames) range("--frames", o.frames, 1, 1000);
  if (o.warmup) range("--warmup", o.warmup, 1, 100);
  if (o.cpuFrames) range("--cpu-frames", o.cpuFrames, 1, 100);
  if (o.threads) range("--threads", o.threads, 1, 256);
  for (std::uint64_t n : o.strands) range("--strands", n, 1, compute::kMaxSceneStrands);
  if (o.subSteps) range("--sub-steps", *o.subSteps, 1, 64);
  if (o.iterations) range("--iterations", *o.iterations, 1, 64);
  if (o.samplesPerSegment) range("--samples", *o.samplesPerSegment, 1, gpu::kMaxSamplesPerSegment);
  if (o.maxBindingMiB) range("--max-binding-mib", *o.maxBindingMiB, 1, 4096);
  if (o.workgroupSize) range("--workgroup-size", *o.workgroupSize, 1, 1024);
}

int runBench(const BenchOptions& options, const DeviceOptions& device) {
  validateBenchOptions(options);
  const std::vector<BenchConfig> configs = configurations(options);
  if (configs.empty()) throw std::invalid_argument("--only: no row is named like \"" + options.only + "\"");
  engine::Context context = makeContext(device);
  // Every pass is built after this, so all of them take the variant's workgroup size.
  compute::ComputePass::setWorkgroupSize(options.workgroupSize.value_or(0));
  BenchRun run;
  run.workgroupSize = compute::ComputePass::workgroupSize();
  run.quick = options.quick;
  run.device = context.deviceName();
  run.driver = context.driverName();
  run.vulkanApi = apiVersion(context.properties().apiVersion);
  run.subgroupSize = context.subgroupSize();
  run.maxStorageBufferRange = context.limits().maxStorageBufferRange;
  run.maxBindingBytes = options.maxBindingMiB
                            ? std::min<std::uint64_t>(std::uint64_t{*options.maxBindingMiB} << 20, run.maxStorageBufferRange)
                            : run.maxStorageBufferRange;
  run.heapBytes = heapBytes(context);
  run.cpuThreads = options.threads ? options.threads : std::max(1u, std::thread::hardware_concurrency());
  run.frames = options.frames ? options.frames : (options.quick ? 3 : 10);
  run.warmup = options.warmup ? options.warmup : (options.quick ? 1 : 3);
  run.cpuFrames = options.cpuFrames ? options.cpuFrames : (options.quick ? 1 : 3);
  {
    const compute::PhysicsDesc physics;
    const compute::RenderDesc render;
    run.subSteps = options.subSteps.value_or(physics.subSteps);
    run.iterations = options.iterations.value_or(physics.lengthIterations);
    run.samplesPerSegment = options.samplesPerSegment.value_or(render.samplesPerSegment);
  }

  measureFloor(context, run);
  BenchRunner runner(context, options, run);
  const Progress progress(configs.size());
  for (std::size_t i = 0; i < configs.size(); ++i) run.rows.push_back(runner.measure(configs[i], i, progress));
  progress.finish();

  printBenchTable(std::cout, run);
  if (options.json) writeBenchJson(*options.json, run);
  if (options.csv) writeBenchCsv(*options.csv, run);
  if (options.plot) writeBenchPlot(*options.plot, run);
  return 0;
}

} // namespace hs::app
