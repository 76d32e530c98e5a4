#include "Bench.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <map>
#include <stdexcept>
#include <thread>
#include <tuple>

#include <unistd.h>

#include "BandwidthPass.h"
#include "Barriers.h"
#include "BenchConfigs.h"
#include "BenchCpuFrame.h"
#include "BenchMeasure.h"
#include "BenchReport.h"
#include "DeviceChoice.h"
#include "ComputePass.h"
#include "Context.h"
#include "DemoScene.h"
#include "DensityCalibration.h"
#include "GpuTimer.h"
#include "Frame.h"
#include "Passes.h"
#include "HeadCollisionPass.h"
#include "HeadDistanceBuffers.h"
#include "LineDetail.h"
#include "RenderedFrame.h"
#include "PreparedScene.h"
#include "Simulation.h"
#include "SyntheticScene.h"
#include "Thousands.h"
#include "WispFormation.h"
#include "hair_shared.h"
#include "keyframe_shared.h"

namespace hs::app {

namespace {

constexpr std::uint32_t kRenderWidth = 1280, kRenderHeight = 720;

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

    const std::uint64_t estimate = compute::Frame::estimateDeviceBytes(layout, config.fullStrands);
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

    if (config.keyFrames || config.render) {
      // Key-frame rows: the key-frame pass (and the hybrid's) and every formation pass, no picture.
      // Render rows: the physics frame and the picture at 1280x720.
      std::optional<PictureOptions> picture;
      if (config.render) {
        picture = PictureOptions{glm::uvec2(kRenderWidth, kRenderHeight)};
        picture->primitive = config.primitive;
        picture->lineTolerance = mRun.lineTolerance;
        picture->lineOcclusion = mRun.lineOcclusion;
        if (config.level < 1.0f)
          picture->lodStrands = static_cast<std::uint64_t>(config.level * static_cast<double>(layout.strandCount()));
      }
      RenderedFrame rendered(mContext, prepared, scene, picture, true, mRun.maxBindingBytes);
      rendered.setPassTimes(true);
      // Below full density the widths the window and --lod N draw: measured on the hairstyle at
      // rest, once for each hairstyle and primitive.
      if (picture && picture->lodStrands) {
        const auto key = std::make_tuple(config.spec.wisps, config.spec.strands, config.spec.pointsPerStrand, config.primitive);
        auto it = mCompensations.find(key);
        if (it == mCompensations.end())
          it = mCompensations.emplace(key, measureCompensationAtRest(mContext, prepared, scene, *picture, scene.render.camera,
                                                                      mRun.maxBindingBytes)).first;
        rendered.renderer()->setCompensation(it->second);
      }
      row.batches = static_cast<std::uint32_t>(rendered.frame().batches().size());
      row.gpuBytes = rendered.frame().deviceBytes();
      row.masses = rendered.frame().massCount();
      const RenderStyle style = styleOf(scene);
      for (std::uint32_t f = 0; f <= warmup + frames; ++f) record(rendered.runAnimationFrame(f, scene.render.camera, style), f);
      row.renderMargin = RenderedFrame::renderCollisionMargin(prepared);
      row.headDistance = smallestHeadDistance(mContext, rendered.frame(), *prepared.distance);
      if (config.render) pictureQuality(row, rendered, prepared, scene);
      fillPasses(row, order, samples, passBytes(rendered.frame(), prepared));
      row.framePasses = passNames(rendered.frame(), warmup + 1, warmup + frames, rendered.picturePasses());
      if (config.keyFrames && !mOptions.noCpu) {
        BenchCpuFrame cpu(prepared, scene, RenderedFrame::renderCollisionMargin(prepared), mRun.cpuThreads);
        cpuFrames(row, cpu);
      }
    } else {
      compute::HeadDistanceBuffers head(mContext, *prepared.distance);
      const float margin = RenderedFrame::renderCollisionMargin(prepared);
      const compute::Frame frame(mContext, prepared, scene,
                                 scene.physics.enabled ? compute::Frame::Motion::Physics : compute::Frame::Motion::Rest,
                                 head, margin, mRun.maxBindingBytes);
      row.batches = static_cast<std::uint32_t>(frame.batches().size());
      row.gpuBytes = frame.deviceBytes() + head.deviceBytes();
      row.masses = frame.massCount();
      engine::GpuTimer timer(mContext, frame.timerSlots());
      for (std::uint32_t f = 0; f <= warmup + frames; ++f) {
        mContext.submitAndWait([&](VkCommandBuffer cmd) {
          timer.begin(cmd);
          frame.record(cmd, &timer, f);
        });
        record(timer.passTimes(), f);
      }
      row.stretchPercent = stretchPercent(mContext, frame);
      row.strandStretchPercent = strandStretchPercent(mContext, frame);
      row.renderMargin = margin;
      row.headDistance = smallestHeadDistance(mContext, frame, *prepared.distance);
      fillPasses(row, order, samples, passBytes(frame, prepared));
      row.framePasses = passNames(frame, warmup + 1, warmup + frames, {});
      if (!mOptions.noCpu) cpuBaseline(row, frame, prepared, scene, margin);
    }
    row.frame = statOf(totals);
    // A picture's cost per render point: its render and, for lines, the strips it draws.
    double pictureMs = 0.0;
    for (const BenchPass& p : row.passes)
      if (p.name == compute::passName(compute::Pass::Render) || p.name == compute::passName(compute::Pass::LineStrips))
        pictureMs += p.gpu.median;
    if (pictureMs > 0.0 && row.renderPoints > 0) row.renderNsPerPoint = pictureMs * 1e6 / static_cast<double>(row.renderPoints);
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

  void cpuBaseline(BenchRow& row, const compute::Frame& frame, const compute::PreparedScene& prepared,
                   const compute::Scene& scene, float margin) {
    BenchCpuFrame cpu(frame, prepared, scene, margin, mRun.cpuThreads);
    cpuFrames(row, cpu);
  }

  void cpuFrames(BenchRow& row, BenchCpuFrame& cpu) {
    // The reference runs each kernel of the chain apart: a pass that folds several of them in is
    // put beside their sum.
    using compute::Pass;
    const std::map<Pass, Pass> folded{{Pass::SpiralRoots, Pass::StrandFormation},   {Pass::ImitatorOffsets, Pass::StrandFormation},
                                      {Pass::Fuzziness, Pass::StrandFormation},     {Pass::SplineExpand, Pass::StrandFormation},
                                      {Pass::HeadCollision, Pass::StrandFormation}, {Pass::SkeletonFrames, Pass::Dynamics}};
    const auto timed = [&row](std::string_view name) {
      return std::any_of(row.passes.begin(), row.passes.end(), [&](const BenchPass& p) { return p.name == name; });
    };
    const auto gpuPassOf = [&](const std::string& name) -> std::string {
      if (timed(name)) return name;
      for (const auto& [part, into] : folded)
        if (name == compute::passName(part) && timed(compute::passName(into))) return std::string(compute::passName(into));
      return {};
    };
    std::map<std::string, std::vector<double>> samples;
    std::vector<double> totals;
    for (std::uint32_t f = 1; f <= mRun.cpuFrames; ++f) {
      double total = 0.0;
      std::map<std::string, double> frame;
      for (const engine::PassTime& t : cpu.run(f)) {
        total += t.milliseconds;
        if (const std::string pass = gpuPassOf(t.name); !pass.empty()) frame[pass] += t.milliseconds;
      }
      for (const auto& [name, ms] : frame) samples[name].push_back(ms);
      totals.push_back(total);
      if (total > 2000.0) break; // one frame of seconds is figure enough beside the GPU's
    }
    for (BenchPass& p : row.passes)
      if (auto it = samples.find(p.name); it != samples.end()) p.cpuMs = medianOf(it->second);
    row.cpuFrameMs = medianOf(totals);
  }

  // The last frame's picture against the ribbons' picture of the same hair and the bare head's.
  void pictureQuality(BenchRow& row, RenderedFrame& rendered, const compute::PreparedScene& prepared,
                      const compute::Scene& scene) {
    const HairRenderer& drawn = *rendered.renderer();
    row.picture = pictureDescription(drawn) + ", " + withThousands(drawn.drawnStrands()) + " of " +
                  withThousands(drawn.strandCount()) + " strands drawn";
    if (drawn.primitive() == StrandPrimitive::Line)
      row.picture += " in " + withThousands(drawn.lineSegments()) + " line segments";
    row.quality = rendered.qualityAgainstRibbons(prepared, scene.render.camera, styleOf(scene));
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
  std::map<std::tuple<std::uint32_t, std::uint64_t, std::uint32_t, StrandPrimitive>, CompensationCurve> mCompensations;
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

// Near-empty dispatches, alone, with a barrier after each, and with a barrier and a timestamp.
void measureDispatches(const engine::Context& context, BenchRun& run) {
  const compute::BandwidthPass tiny(context, 1024); // 64 vec4: one workgroup
  const std::uint32_t n = run.quick ? 50 : 200;
  engine::GpuTimer timer(context, n + 1);
  const auto perDispatch = [&](bool barriers, bool timestamps) {
    std::vector<double> ms;
    for (std::uint32_t repeat = 0; repeat <= (run.quick ? 2u : 5u); ++repeat) {
      context.submitAndWait([&](VkCommandBuffer cmd) {
        timer.begin(cmd);
        for (std::uint32_t i = 0; i < n; ++i) {
          tiny.record(cmd);
          if (barriers) engine::computeToCompute(cmd);
          if (timestamps) timer.mark(cmd, "dispatch");
        }
        if (!timestamps) timer.mark(cmd, "dispatches");
      });
      double total = 0.0;
      for (const engine::PassTime& t : timer.passTimes()) total += t.milliseconds;
      if (repeat > 0) ms.push_back(total / n);
    }
    return statOf(ms).median;
  };
  run.dispatchCount = n;
  run.dispatchMs = perDispatch(false, false);
  run.dispatchBarrierMs = perDispatch(true, false);
  run.dispatchTimestampMs = perDispatch(true, true);
}

// A STREAM-style triad on the host's threads: three float arrays of `bytes / 3` each, a = b + s c,
// split in contiguous blocks per thread; counted as the bytes of the three arrays (writes
// allocate, so the real traffic is higher, as it is for the copy kernel's writes).
void measureTriad(BenchRun& run) {
  const std::uint64_t bytes = run.floorBytes;
  const std::size_t n = static_cast<std::size_t>(bytes / (3 * sizeof(float)));
  std::vector<float> a(n, 0.0f), b(n, 1.0f), c(n, 2.0f);
  const unsigned threads = std::max(1u, run.cpuThreads);
  const auto triad = [&](std::size_t begin, std::size_t end) {
    float* __restrict out = a.data();
    const float* __restrict x = b.data();
    const float* __restrict y = c.data();
    for (std::size_t i = begin; i < end; ++i) out[i] = x[i] + 3.0f * y[i];
  };
  std::vector<double> ms;
  const std::uint32_t repeats = run.quick ? 3 : 8;
  for (std::uint32_t r = 0; r <= repeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    std::vector<std::thread> workers;
    for (unsigned t = 0; t < threads; ++t) workers.emplace_back(triad, n * t / threads, n * (t + 1) / threads);
    for (std::thread& w : workers) w.join();
    const double elapsed = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (r > 0) ms.push_back(elapsed);
  }
  run.triadBytes = std::uint64_t{n} * 3 * sizeof(float);
  run.triadMs = statOf(ms);
  run.triadGBps = static_cast<double>(run.triadBytes) / (run.triadMs.median * 1e6);
  if (a[n / 2] != 7.0f) throw std::logic_error("bench: the host triad computed a wrong value");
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
  if (o.collision != "sample" && o.collision != "bound" && o.collision != "control")
    throw std::invalid_argument("--collision: expected sample, bound or control, got \"" + o.collision + "\"");
  if (o.lineTolerance && !(*o.lineTolerance >= 0.0f && *o.lineTolerance <= 16.0f))
    throw std::invalid_argument("--line-tolerance: expected 0 to 16 pixels, got " + std::to_string(*o.lineTolerance));
  if (o.lineOcclusion != "on" && o.lineOcclusion != "off")
    throw std::invalid_argument("--line-occlusion: expected on or off, got \"" + o.lineOcclusion + "\"");
  if (o.formation != "separate" && o.formation != "fused")
    throw std::invalid_argument("--formation: expected separate or fused, got \"" + o.formation + "\"");
}

int runBench(const BenchOptions& options, const DeviceOptions& device) {
  validateBenchOptions(options);
  const std::vector<BenchConfig> configs = configurations(options);
  const bool windowRows = wantsWindowRows(options);
  if (configs.empty() && !windowRows)
    throw std::invalid_argument("--only: no row is named like \"" + options.only + "\"");
  engine::Context context = makeContext(device);
  // Every pass is built after this, so all of them take the variant's workgroup size.
  compute::ComputePass::setWorkgroupSize(options.workgroupSize.value_or(0));
  compute::HeadCollisionPass::setMethod(options.collision == "sample"  ? compute::CollisionMethod::Sample
                                        : options.collision == "bound" ? compute::CollisionMethod::Bound
                                                                       : compute::CollisionMethod::Control);
  compute::WispFormation::setMethod(options.formation == "separate" ? compute::FormationMethod::Separate
                                                                    : compute::FormationMethod::Fused);
  BenchRun run;
  run.formation = options.formation;
  run.workgroupSize = compute::ComputePass::workgroupSize();
  run.wispWorkgroupSize = options.workgroupSize.value_or(gpu::kWispWorkgroupSize);
  run.collision = options.collision;
  run.lineTolerance = options.lineTolerance.value_or(kLineTolerancePixels);
  run.lineOcclusion = options.lineOcclusion == "on";
  run.quick = options.quick;
  run.device = context.deviceName();
  run.driver = context.driverName();
  run.vulkanApi = apiVersion(context.properties().apiVersion);
  run.subgroupSize = context.subgroupSize();
  run.maxStorageBufferRange = context.limits().maxStorageBufferRange;
  run.maxBindingBytes = options.maxBindingMiB
                            ? std::min<std::uint64_t>(std::uint64_t{*options.maxBindingMiB} << 20, run.maxStorageBufferRange)
                            : run.maxStorageBufferRange;
  run.heapBytes = context.deviceHeapBytes();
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
  measureTriad(run);
  measureDispatches(context, run);
  if (!configs.empty()) {
    BenchRunner runner(context, options, run);
    const Progress progress(configs.size());
    for (std::size_t i = 0; i < configs.size(); ++i) run.rows.push_back(runner.measure(configs[i], i, progress));
    progress.finish();
  }
  // The window makes its own device (DesktopWindow), as `sketch` does.
  if (windowRows) run.window = measureWindowRows(options, device, context);

  printBenchTable(std::cout, run);
  if (options.json) writeBenchJson(*options.json, run);
  if (options.csv) writeBenchCsv(*options.csv, run);
  if (options.plot) writeBenchPlot(*options.plot, run);
  return 0;
}

} // namespace hs::app
